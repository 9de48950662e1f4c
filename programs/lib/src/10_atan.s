. blr 1506 1510 ; tables
* part 5: the arctan core (used by arctan and atan2). t = |x| as a 10-digit mantissa tm and characteristic ct
* (also the entry for atan2's quotient). the core atc gives theta = atan t:
* t < 0.2679491924 (2 - sqrt 3): theta = t (1 + w(t*t)), w a 5-term chebyshev
* fit of atan(t)/t - 1 on z = t*t <= 0.0718 (1506-1510, error 2e-11), kept in
* relative form; 0.268 <= t < 1: q = (t - r3)/(1 + r3 t), r3 = 1/sqrt 3, and
* theta = pi/6 + atan q; t = 1: pi/4; t > 1: u = 1/t (dvr), theta = pi/2 -
* atan u or pi/3 - atan q(u). fixed point e10, 20-digit sums, then norm.
* returns upper = theta packed (positive), t26/t27 = theta e10 (20 digits).
* atc (internal): the core.
atc std atx
. ldd sixty
. std nmb ; norm: e10
. ral t24
. slo fifty
. bmi ata . ; t < 0.1
. nze atg . ; t >= 1
. ral t23
. slo atbd
. bmi ata atb ; t < 0.268
ata ral t24 ; small t
. rsa 8002
. axa 0050 ; a = 50-ct
. rau t23
. sxa 0010
. bma ata1 .
. ral t23 ; t < 1e-10: theta = t
. stl t3
. ral t24
. bmi atz . ; underflow (atan2)
. stl pkc
. ral zero
. stl t26
. stl t27 ata2
ata1 axa 0010
. srd 0000
. srt 0000/a ; t e10
. stl t1
. rau t1
. mpy t1
. stu hz ; z e10
. raa 1510
. rab 0004
. ldd atr2 hor
atr2 stu t2 ; w
. mpy t1
. aup t1 ; theta e20
. stu t27
. ral zero
. stl t26 ; theta e10
. rau t2
. mpy t23 ; tm w
. aup t23 ; tm (1 + w)
. ldd atr3 nrmx
atr3 stu t3
. ral t24
. slo nxk
. stl pkc ; ct - shifts
ata2 ral t3
. ldd atr4 pack
atr4 nop 0000 atx
atz ral zero ; theta = 0
. stl t26
. stl t27
. rau zero atx
atb ral t23 ; 0.268 <= t < 1
. ldd atr5 atrd
atr5 ldd atr6 atk
atr6 alo pi6 atfin ; pi/6 + atan q
atg ral t24 ; t >= 1
. slo s51
. nze atg2 .
. ral t23
. slo ten9
. nze atg2 . ; t = 1:
. rau zero
. alo pi4 atfin ; pi/4
atg2 rau ten8
. dvr t23 ; 1e18/tm
. stl t8
. ral t24
. raa 8002
. sxa 0052 ; a = ct-52
. ral t8
. bma atg3 .
. sxa 0010
. bma atg6 .
. rau one ; u = 0: pi/2
. alo pi2 atfin
atg6 axa 0010
. srt 0000/a atg4
atg3 slt 0001 atg4
atg4 stl t9 ; u e10
. slo atbd
. bmi atg5 .
. ral t9 ; u >= 0.268
. ldd atr7 atrd
atr7 ldd atr8 atk
atr8 stl t10
. rau one
. alo pi3
. slo t10 atfin ; pi/3 - atan q
atg5 ral t9
. stl t5
. ldd atr9 atk
atr9 stl t10
. rau one
. alo pi2
. slo t10 atfin ; pi/2 - atan u
atfin stu t26 ; theta e10
. stl t27
. ldd atra norm
atra nop 0000 atx
* atrd (internal): lower = v e10 (0.268..1). t5 = q = (v - r3)/(1 + r3 v) e10.
atrd std arx
. stl t4
. slo atr3c
. stl t6 ; v - r3
. rau atr3c
. mpy t4 ; r3 v e20
. srt 0009
. srd 0002 ; r3 v e9
. alo ten9
. stl t7 ; 1 + r3 v, e9
. rau t6
. srt 0001
. dvr t7
. stl t5 arx ; q e10
* atk (internal): t5 = q e10, |q| <= 0.268. lower = atan q e10, upper 0.
atk std akx
. rau t5
. mpy t5
. stu hz ; z e10
. raa 1510
. rab 0004
. ldd akr hor
akr mpy t5 ; q w
. ral 8003
. alo t5 akx ; q + q w
atbd = +2679491924 ; 2 - sqrt 3
atr3c = +5773502692 ; 1/sqrt 3
ten8 = +0100000000
pi6 = +5235987756 ; pi/6 e10
pi4 = +7853981634 ; pi/4
pi3 = +0471975512 ; pi/3 - 1
pi2 = +5707963268 ; pi/2 - 1
1506 = -3333333331 ; atan fit w(z)/z
1507 = +1999998282
1508 = -1428378798
1509 = +1103490852
1510 = -0783865598
ten9 = +1000000000
fifty = +0000000050
