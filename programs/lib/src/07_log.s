. blr 1435 1445 ; tables
. blr 1450 1471
. blr 1446 1449
* log: natural logarithm, x = 0.m x 10**e > 0. tlu on the bounds
* 10**((j-9.5)/10) (1450-1460) picks j = 0..10 with m near a(j) =
* 10**((j-10)/10) (a(j) e9 rounded in 1435-1445). n = 10e + j - 10. then
* ln x = n ln10/10 (20 digits, two words) + delta(j) + 2 atanh(s), s = (m-a)/(m+a),
* |s| < 0.058, delta(j) = ln a(j) - (j-10) ln10/10 for the rounded a(j) (1461-1471, e16).
* s = (m-a) e10 / (m+a) e9 by two div: s e21 (20 digits). 2 atanh(s) = 2s (1 + w),
* w = z/3 + z**2/5 + z**3/7 + z**4/9, z = s*s (lgat). the sum in fixed point e16 (20
* digits), then norm. n = 0 (x in 0.891..1.122, j = 0 or 10, delta = 0): nothing
* cancels, ln x = 2 s(1+w) goes to norm as s e19, so it keeps about 13 significant
* digits down to x = 1 +- 1e-8 (x - 1 = m - a is exact). x = 1: 0. x <= 0: hlt 0107.
log1 nzu lg1 . ; x = 0
. hlt 0107 xlog
lg1 bmi lger .
. srt 0002 ; upper m
. stu t0
. ram 8002
. srt 0008 ; lower c
. stl t1
. rau t0
. slt 0002 ; m x 100
. stu t2
. ral zero
. ldd t2 ; search argument
. tlu 1450 ; lower 8-5 = 1450+j
. srt 0004
. raa 8002 ; a = 1450+j
. ral t1
. slt 0001 ; 10c
. alo 8005 ; + 1450 + j
. slo kk960
. stl t3 ; n = 10e+j-10
. nze lgg . ; n = 0: near 1
. ral s51
. stl nmb lgh ; scale e19
lgg ral lgc54
. stl nmb ; scale e16
lgh sxa 1450 ; a = j
. ral 8005
. stl t13 ; j
. ral t0
. slt 0001 ; m e9
. stl t4
. alo 1435/a
. stl t5 ; m + a
. rau t4
. sup 1435/a ; m - a
. slt 0001 ; e10
. div t5 ; q1 = s e11
. stl t6
. rau 8003 ; remainder
. div t5 ; q2
. stl t9
. rau t6
. mpy t6
. stu hz ; z e12
. rau t6
. alo t9 ; q = s e21
. ldd lgr1 lgat
lgr1 stu t7
. stl t8
. ral t3
. nze lgn . ; n = 0:
. rau t7
. alo t8
. srt 0002
. stu t7
. stl t8
. aup t7
. alo t8 ; 2 s(1+w) e19
. nze lgsg .
. rau zero xlog ; x = 1
lgn rau t7
. alo t8
. srt 0005 ; s(1+w) e16
. stu t7
. stl t8
. ral t13
. raa 8002 ; a = j again
. rau t3
. mpy lgkl ; n k(low part)
. srt 0004
. stl t14
. rau t3
. mpy lgk ; n k
. slt 0006 ; e16
. alo t14
. alo 1461/a ; + delta e16
. aup t7
. alo t8
. aup t7
. alo t8 ; + 2 atanh
lgsg bmi lgng .
lgps ldd lgr2 norm ; r e10 > 0
lgr2 nop 0000 xlog
lgng stu t8 ; r < 0: negate
. stl t9
. rsu t8
. slo t9
. ldd lgr3 norm
lgr3 rsu 8003 xlog
lger hlt 0107 xlog ; x <= 0
* lgat (internal): acc = q = s x 10**e (20 digits, |s| < 0.06), t6 = its upper
* word, hz = z e12 (z = s*s). returns acc = q (1 + w), w = z/3 + z**2/5 + z**3/7 +
* z**4/9 (error 5e-15) formed by hor in u = 100 z (coefficients c/100**i, 1446-1449)
* as w e12.
lgat std lgax
. stu t7
. stl t8
. raa 1449 ; w(z)
. rab 0003
. ldd lgr6 hor ; w e12
lgr6 mpy t6
. srt 0002 ; q w
. aup t7
. alo t8 lgax ; q(1+w)
1446 = +3333333333 ; w(z)/z = 1/3
1447 = +0020000000 ; + u/500
1448 = +0000142857 ; + u*u/70000
1449 = +0000001111 ; + u**3/9e6
lgc54 = +0000000054
lgk = +2302585092 ; ln10/10 e10
lgkl = +9940456840 ; and the rest e20
kk960 = +0000001960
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
1461 = +0000000000 ; delta(0) e16
1462 = -0014251577
1463 = -0015528576
1464 = -0024903390
1465 = -0006009747
1466 = -0000532462
1467 = +0011215642
1468 = +0007436896
1469 = -0007610550
1470 = +0003471090
1471 = +0000000000 ; delta(10)
