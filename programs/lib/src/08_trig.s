. blr 1472 1472 ; tables
. blr 1474 1474
. blr 1477 1477
. blr 1479 1479
. blr 1494 1502
* part 3: sin, cos (one routine; the vector entries share the exit word tgex)
* and tan (= sin/cos by two passes and one fdv).
*
* reduction: |x| <= pi/4: r = x exactly, k = 0. otherwise k = round(x 2/pi)
* (mantissa times 0.6366197724, shifted and rounded by srd), and r = x - k pi/2
* with pi/2 in three parts (cody-waite): p1 = 1.570796327, p2 = -2.051033808e-10,
* p3 = 3.132169164e-20. x e9 - k p1 is exact (16 digits); r e19 = (x e9 - k
* p1) e10 + k |p2| e19 - k p3 e19, good to 1e-19 absolute (k <= 636620).
* r e19 is normalised (nrmx) to rm (10 digits) with c(r) = 51 - shifts, and
* z = r*r e10. kernels in fixed point: sin r = r (1 + ps(z)), ps a 4-term
* chebyshev fit (error 2e-11, 1494-1497); cos r = 1 + pc(z), 5 terms (error
* 2e-13, 1498-1502); fits on z = 0..0.62. quadrant (k + 0 for sin, 1 for cos)
* mod 4 by mpy with 0.25 and the branch table 1472-1479: s, c, -s, -c.
* |x| > 1e6: hlt 0103 (sin, cos), hlt 0104 (tan). |x| < 1e-10: sin x = x,
* cos x = 1.
sin1 ldd zero
. std t0 ; offset 0
. std t27 trig ; not tan
cos1 ldd one
. std t0 ; offset 1
. ldd zero
. std t27 trig
trig stu t1 ; x
. rau tgmax
. fsm t1 ; 1e6 - |x|
. bmi tger .
. rau t1
. srt 0002
. stu t2 ; signed m
. ram 8002
. srt 0008
. stl t3 ; c
. rau tgp4
. fsm t1 ; pi/4 - |x|
. bmi tgbig .
. ral t3 ; small: r = x
. rsa 8002
. axa 0039 ; a = 39-c
. bma tgs2 . ; c > 39
. ral t0 ; tiny x
. nze tgt1 tgtx
tgtx rau t1 tgex ; sin x = x
tgt1 rau fone tgex ; cos x = 1
tgs2 raa 8002 ; a = c
. sxa 0048
. ral t2
. bma tgs3 . ; c < 48
. slt 0009
. slt 0000/a tgk0
tgs3 axa 0009
. slt 0000/a tgk0 ; m e(c-39)
tgk0 ldd zero
. std t4 tgr ; k = 0
tgbig ral t3 ; reduce
. rsa 8002
. axa 0058 ; a = 58-c
. rau t2
. mpy tgtp ; m 2/pi
. srd 0000
. srd 0000/a ; k = round(2x/pi)
. stl t4
. ral t3
. raa 8002
. sxa 0049 ; a = c-49
. ral t2
. slt 0000/a ; x e9
. stu t5
. stl t6
. rau t4
. mpy tgp1 ; k p1 e9
. stu t7
. stl t8
. rau t5
. alo t6
. slo t8
. sup t7 ; d = x - k p1
. stl t9
. rau t4
. mpy tgp2 ; k |p2| e19
. stu t10
. stl t11
. rau t4
. mpy tgp3 ; k p3 e29
. stu t12
. rau t9 ; d e19
. alo t11
. aup t10
. slo t12 tgr ; r e19
tgr bmi tgrn . ; r e19 in acc
. ldd one
. std t13 tgr2 ; sign of r
tgrn ldd mone
. std t13
. stu t14 ; negate
. stl t15
. rsu t14
. slo t15 tgr2
tgr2 stu t14 ; |r| e19
. stl t15
. srt 0009
. stl t16 ; |r| e10
. rau t16
. mpy t16
. stu hz ; z e10
. rau t14
. alo t15
. ldd tgr3 nrmx
tgr3 stu t17 ; rm
. ral s51
. slo nxk
. stl t18 ; c(r)
. ral t27
. nze tnmn . ; tan (09_tan)
. ral t4 ; quadrant
. alo t0
. alo k4m
. stl t19
. rau quart
. mpy t19 ; (k+of)/4
. ral 8002
. srt 0009 ; 0 2 5 7
. raa 8002
. nop 0000 1472/a
1472 nop 0000 tq0
1474 nop 0000 tq1
1477 nop 0000 tq2
1479 nop 0000 tq3
tq0 ral t13 ; +s
. stl t20 tqs
tq2 rsl t13 ; -s
. stl t20 tqs
tq1 ral one ; +c
. stl t20 tqc
tq3 rsl one ; -c
. stl t20 tqc
tqs ldd tqsr ksin
tqsr nop 0000 tgfin
tqc ldd tqcr kcos
tqcr nop 0000 tgfin
* ksin (internal): sin r = 0.t21 x 10**(pkc-50), t21 10 digits.
ksin std ksx
. raa 1497 ; ps(z)
. rab 0003
. ldd ksr0 hor
ksr0 mpy t17 ; rm ps
. aup t17 ; rm + rm ps
. ldd ksr nrmx
ksr stu t21
. ral t18
. slo nxk
. stl pkc ksx ; c(r)-shifts
* kcos (internal): cos r = 0.t21 x 10**(pkc-50).
kcos std kcx
. raa 1502 ; pc(z)
. rab 0004
. ldd kcr0 hor
kcr0 ral 8003
. aup one ; 1 + pc
. ldd kcr nrmx
kcr stu t21
. ral sixty
. slo nxk
. stl pkc kcx ; 60-shifts
tgfin ral t21
. ldd tgfr pack
tgfr stu t22 ; apply sign
. ral t20
. bmi tgfn .
. rau t22 tgex
tgfn rsu t22 tgex
tger ral t27 ; |x| > 1e6
. nze tge4 .
. hlt 0103 tgex ; sin, cos
tge4 hlt 0104 tgex ; tan
tgmax = +1000000057 ; 1e6
tgp4 = +7853981650 ; pi/4
tgtp = +6366197724 ; 2/pi
tgp1 = +1570796327 ; p1
tgp2 = +2051033808 ; -p2 e19
tgp3 = +3132169164 ; p3 e29
k4m = +0004000000
quart = +2500000000 ; 0.25
1494 = -1666666666 ; sin fit ps
1495 = +0083333319
1496 = -0001984007
1497 = +0000027248
1498 = -5000000000 ; cos fit pc
1499 = +0416666666
1500 = -0013888885
1501 = +0000247998
1502 = -0000002724
