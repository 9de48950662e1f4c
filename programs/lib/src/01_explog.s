* part 2: norm, exp, log.
*
* norm (internal): acc (20 digits) = v > 0, 1e8 <= v < 1e19, standing for
* v x 10**(nmb-70). returns the rounded float in the upper acc, lower 0:
* slt 1, sct (k shifts), c = nmb-1-k, pack. call: ldd ret / norm.
norm std nmx
. slt 0001 ; v x 10
. sct 0000 ; normalise
. stu nmy ; 10 digits
. slt 0008
. ral 8002
. srt 0008 ; lower = k
. stl nmk
. ral nmb
. slo one
. slo nmk
. stl pkc ; c = nmb-1-k
. ral nmy
. ldd nmr pack
nmr nop 0000 nmx
*
* exp: e**x. y = x log10(e) is formed exactly enough in fixed point: the 8-digit
* mantissa times log10(e) = 0.4342944819 (mpy, 18 digits) shifted right 58-c
* places gives y e10; adding 60 e10 makes it positive: upper = n+60 with n =
* floor(y), lower = f e10, f in [0,1). j = first digit of f, u = the other nine
* digits (e10). 10**f = t(j) (1 + q(u)), t(j) = 10**(j/10)/10 (table 1425-1434,
* 10 digits) and q(u) = 10**(u/10) - 1 = u p(u), p a degree-5 chebyshev fit
* (error 4e-12). y = t(j) (1+q) in [0.1,1) e10 is packed with c = n+51.
* x > 112.82666 (result >= 1e49): hlt 0106. x < -117.43183: +0 (underflow).
* |x| < 1e-9: 1.0.
exp1 stu exx
. fsb exmax ; x - xmax
. bmi exa .
. nzu exer . ; x > xmax
exa rau exx
. fsb exmin ; x - xmin
. bmi exun . ; underflow
. rau exx
. srt 0002 ; upper +-m
. stu exm
. ram 8002
. srt 0008 ; lower c
. rsa 8002
. axa 0058 ; a = 58-c
. sxa 0017
. bma exb . ; c > 41
. rau fone xexp ; tiny x: 1.0
exb axa 0007 ; a = 48-c
. rau exm
. mpy exl ; m log10 e
. bma exc . ; shift < 10
. srd 0000 ; shift 10
. srt 0000/a exd ; and 48-c more
exc axa 0010 ; a = 58-c
. srt 0000/a exd
exd aup sixty ; (y+60) e10
. stu exn ; n+60
. ral 8002 ; f e10
. slt 0001 ; upper j, lower u
. stl exu
. raa 8003 ; a = j
. rau exc0 ; horner
. mpy exu
. rau 8003
. aup exc1
. mpy exu
. rau 8003
. aup exc2
. mpy exu
. rau 8003
. aup exc3
. mpy exu
. rau 8003
. aup exc4
. mpy exu
. rau 8003
. aup exc5
. mpy exu ; q = u p(u)
. rau 8003
. mpy 1425/a ; q t(j)
. rau 8003
. aup 1425/a ; y = t(j)(1+q)
. stu exy
. ral exn
. slo nine
. stl pkc ; c = n+51
. ral exy
. ldd exr pack
exr nop 0000 xexp
exun rau zero xexp ; underflow: 0
exer hlt 0106 xexp ; overflow
exmax = +1128266653 ; 112.82666
exmin = -1174318353 ; -117.43183
exl = +4342944819 ; log10 e
nine = +0000000009
exc0 = +0000002286 ; p(u) coeffs
exc1 = +0000053691 ; chebyshev
exc2 = +0001171384 ; fit of
exc3 = +0020346756 ; (10**(u/10)
exc4 = +0265094908 ; -1)/u
exc5 = +2302585093 ; on 0..1
1425 = +1000000000 ; 10**(0/10)/10
1426 = +1258925412 ; 10**(1/10)/10
1427 = +1584893192
1428 = +1995262315
1429 = +2511886432
1430 = +3162277660
1431 = +3981071706
1432 = +5011872336
1433 = +6309573445
1434 = +7943282347 ; 10**(9/10)/10
*
* log: natural logarithm, x = 0.m x 10**e > 0. tlu on the bounds
* 10**((j-9.5)/10) (1450-1460) picks j = 0..10 with m near a(j) =
* 10**((j-10)/10) (a(j) e9 rounded in 1435-1445). n = 10e + j - 10. then
* ln x = n ln10/10 + delta(j) + 2 atanh(s), s = (m-a)/(m+a), |s| < 0.058,
* delta(j) = ln a(j) - (j-10) ln10/10 for the rounded a(j) (1461-1471, e10).
* 2 atanh(s) = 2s (1 + w), w = z/3 + z*z/5 + z**3/7, z = s*s (error 1e-11).
* all in fixed point e10, then norm. n = 0 (x in 0.891..1.122): no cancelling
* terms; s = (x-1)/(x+1) with x-1 exact and scaled up by sct before the
* division, so the result keeps its relative precision. x <= 0: hlt 0107.
log1 nzu lg1 . ; x = 0
. hlt 0107 xlog
lg1 bmi lger .
. srt 0002 ; upper m
. stu lgm
. ram 8002
. srt 0008 ; lower c
. stl lgc
. rau lgm
. slt 0002 ; m x 100
. stu lgw
. ral zero
. ldd lgw ; search argument
. tlu 1450 ; lower 8-5 = 1450+j
. srt 0004
. raa 8002 ; a = 1450+j
. ral lgc
. slt 0001 ; 10c
. alo 8005 ; + 1450 + j
. slo kk960
. stl lgn ; n = 10e+j-10
. nze lgg lgz ; n = 0: near 1
lgg sxa 1450 ; a = j
. ral sixty
. stl nmb ; scale e10
. ral lgm
. slt 0001 ; m e9
. stl lgm9
. alo 1435/a
. stl lgs ; m + a
. ral lgm9
. slo 1435/a ; m - a
. rau 8002
. dvr lgs ; q = s e10
. stl lgq
. ldd lgr1 lgat
lgr1 stu lgv ; q(1+w)
. rau lgn
. mpy lgk ; n k
. alo 1461/a ; + delta
. alo lgv
. alo lgv ; + 2 atanh
. bmi lgng .
lgps ldd lgr2 norm ; r e10 > 0
lgr2 nop 0000 xlog
lgng stu lgh ; r < 0: negate
. stl lgl
. rsu lgh
. slo lgl
. ldd lgr3 norm
lgr3 rsu 8003 xlog
lger hlt 0107 xlog ; x <= 0
* near 1: x e9 = m e9 (c=50) or m e10 (c=51), d = x e9 - 1e9 exact.
lgz ral lgc
. raa 8002
. sxa 0049 ; a = 1 or 2
. ral lgm
. slt 0000/a ; x e9
. stl lgm9
. alo ten9
. stl lgs ; x+1
. ral lgm9
. slo ten9 ; d = x-1
. nze lgz2 .
. rau zero xlog ; x = 1
lgz2 stl lgd
. ram lgd
. rau 8002 ; upper |d|
. sct 0000 ; k shifts
. stl lgks
. rau 8003
. srt 0001
. dvr lgs ; q = |s| e(9+k)
. stl lgq
. ral lgks
. raa 8002
. axa 8002 ; a = 2k
. sxa 0010 ; a = 2k-10
. rau lgq
. mpy lgq ; q*q
. srt 0008
. bma lgz3 . ; 2k < 10
. srd 0000 ; 10 more
. srt 0000/a lgz6
lgz3 axa 0010
. srt 0000/a lgz6 ; z e10
lgz6 stl lgzz
. ldd lgr4 lgpw
lgr4 rau 8003
. mpy lgq
. rau 8003
. aup lgq ; v = q(1+w)
. ral 8003
lgz4 stl lgv
. ral sixty ; 2v x 10**(-9-k)
. alo one
. slo lgks
. stl nmb ; nmb = 61-k
. ral lgv
. alo lgv ; 2v
. ldd lgr5 norm
lgr5 stu lgv
. ral lgd
. bmi lgz5 .
. rau lgv xlog
lgz5 rsu lgv xlog
* lgat (internal): lower = q = s e10 (|s| < 0.06). returns upper = q(1+w).
lgat std lgax
. stl lgq
. rau lgq
. mpy lgq
. rau 8003 ; z e10
. stu lgzz
. ldd lgr6 lgpw
lgr6 rau 8003
. mpy lgq
. rau 8003
. aup lgq lgax ; q(1+w)
* lgpw (internal): lgzz = z e10. returns upper = w = z(1/3 + z(1/5 + z/7)).
lgpw std lgpx
. rau lgc7
. mpy lgzz
. rau 8003
. aup lgc5
. mpy lgzz
. rau 8003
. aup lgc3
. mpy lgzz lgpx ; w
lgc7 = +1428571429 ; 1/7
lgc5 = +2000000000 ; 1/5
lgc3 = +3333333333 ; 1/3
lgk = +2302585093 ; ln10/10
kk960 = +0000001960
ten9 = +1000000000
1435 = +0100000000 ; a(0) e9
1436 = +0125892541
1437 = +0158489319
1438 = +0199526231
1439 = +0251188643
1440 = +0316227766
1441 = +0398107171
1442 = +0501187234
1443 = +0630957344
1444 = +0794328235
1445 = +1000000000 ; a(10) e9
1450 = +1122018455 ; tlu bound 0
1451 = +1412537545
1452 = +1778279411
1453 = +2238721139
1454 = +2818382932
1455 = +3548133893
1456 = +4466835922
1457 = +5623413252
1458 = +7079457844
1459 = +8912509382
1460 = +9999999999 ; bound 10
1461 = +0000000000 ; delta(0) e10
1462 = -0000000014
1463 = -0000000016
1464 = -0000000025
1465 = -0000000006
1466 = -0000000001
1467 = +0000000011
1468 = +0000000007
1469 = -0000000008
1470 = +0000000003
1471 = +0000000000 ; delta(10)
