. blr 1511 1520 ; tables
* part 8c: the smallest arctan and atan2, in floating point (fdv, fmp, fad), loaded
* instead of 14_atanfp only when a program's selection does not fit even with that
* (docs/runtime.md, space; about 2 units of the 8th digit). arctan(x) =
* atan2(x, 1). a = |y|, b = |x|; t = a/b or b/a (swap) in 0..1 (fdv); t >
* tan(pi/8): v = (t-1)/(t+1) with 1-t formed exactly as (0.99999999-t)+1e-8 (the
* 653 aligns without a guard digit, so 1.0-t would lose t's last digit), k4 = 1
* (pi/4 units); else v = t. w = v (1 + z p(z)) (1 + z p as 0.99999999 + (z p + 1e-8)),
* z = v*v, p a 6-term chebyshev fit (error 1e-10) of atan(v)/v - 1 over
* z <= 0.1716. swap: k4 = 2-k4, w = -w; x < 0: k4 = 4-k4, w = -w. theta =
* k(k4)lo + w, then + k(k4)hi (k4 pi/4 in two words, 1511-1520), sign of y.
* about 1-2 units of the 8th digit (the fp division and reduction round).
* x = 0: +-pi/2; y = 0: 0 or pi; both 0: hlt 0105.
as21 stu t20 ; y
. rau 1420
. stu t21 ; x
. nzu cs1 .
. rau t20 ; x = 0
. nzu cs0 .
. hlt 0105 xatn2 ; both zero
cs0 ral t20
. bmi cs0n .
. rau 1513 xatn2 ; pi/2
cs0n rsu 1513 xatn2
cs1 rau t20
. nzu cs2 .
. rau t21 ; y = 0
. bmi cspi .
. rau zero xatn2
cspi rau 1515 xatn2 ; pi
cs2 ram t20
. rau 8002
. stu t22 ; a = |y|
. ram t21
. rau 8002
. stu t23 ; b = |x|
. fsb t22 ; b - a
. bmi csw .
. ldd zero
. std t27 ; no swap
. rau t22
. fdv t23 cs3 ; t = a/b
csw ldd one
. std t27 ; swap
. rau t23
. fdv t22 cs3 ; t = b/a
cs3 stu t24 ; t in 0..1
. ral zero
. stl t25 ; k4 = 0
. rau t24
. fsb ctp8 ; t - tan(pi/8)
. bmi cs4 .
. rau c999 ; reduce: 1 - t is
. fsb t24 ; exact as
. fad c1e8 ; (0.99999999-t)+1e-8
. stu t22
. rau t24
. fad fone
. stu t23 ; 1 + t
. rsu t22
. fdv t23
. stu t24 ; v = (t-1)/(t+1)
. ral one
. stl t25 cs4 ; k4 = 1
cs4 rau t24 ; v
. fmp t24
. stu t22 ; z
. rau cat5 ; horner
. fmp t22
. fad cat4
. fmp t22
. fad cat3
. fmp t22
. fad cat2
. fmp t22
. fad cat1
. fmp t22
. fad cat0
. fmp t22 ; z p (< 0)
. fad c1e8
. fad c999 ; 1 + z p, 8 digits
. fmp t24 ; w = v (1 + z p)
. stu t22
. ral t27
. nze cs5 cs6 ; swapped
cs5 ral c2
. slo t25
. stl t25 ; k4 = 2-k4
. rsu t22
. stu t22 cs6 ; w = -w
cs6 rau t21
. bmi cs7 cs8 ; x < 0
cs7 ral c4
. slo t25
. stl t25 ; k4 = 4-k4
. rsu t22
. stu t22 cs8
cs8 ral t25
. raa 8002 ; a = k4
. rau t22
. fad 1516/a ; + k lo
. fad 1511/a ; + k hi
. stu t22
. ral t20
. bmi cs9 . ; sign of y
. rau t22 xatn2
cs9 rsu t22 xatn2
ctp8 = +4142135650 ; tan(pi/8)
c999 = +9999999950 ; 0.99999999
c1e8 = +1000000043 ; 1e-8
c2 = +0000000002
c4 = +0000000004
cat5 = +5047937449 ; atan fit p(z)
cat4 = -8624598249
cat3 = +1107135550
cat2 = -1428415150
cat1 = +1999997750
cat0 = -3333333350
1511 = +0000000000 ; k4 pi/4, hi
1512 = +7853981650
1513 = +1570796351
1514 = +2356194551
1515 = +3141592751
1516 = +0000000000 ; k4 pi/4, lo
1517 = +3397448342
1518 = +2679489743
1519 = -9807655142
1520 = -4641020743
