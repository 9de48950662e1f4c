. blr 1521 1526 ; table
* part 8: compact arctan and atan2, loaded instead of 10_atan/11_atan2/13_arctan
* when a program's selection does not fit with those (docs/runtime.md, space).
* arctan(x) = atan2(x, 1). fixed point with the shared hor and pack: a = |y|,
* b = |x|; n/d = a/b or b/a (swap) <= 1. q = the 10-digit quotient of the
* mantissas (dvr), t = q x 10**(-e). t > tan(pi/8) (e = 10) or t = 1 (e = 9):
* v = (t-1)/(t+1) e10 (dvr), k4 = 1 (pi/4 units); else k4 = 0 and x = t e10.
* w = x (1 + z p(z)), z = x*x e10, p a 6-term chebyshev fit (1521-1526, error 3e-11
* absolute) of (atan(v)/v - 1)/z on z <= 0.1716. swap: k4 = 2-k4, w = -w; x < 0:
* k4 = 4-k4, w = -w. k4 = 0: theta = t (1 + z p) in relative form (q (1 + z p) with
* c = 60-e), so tiny ratios keep all digits; else theta = k4 pi/4 + w in fixed point
* e10 (k4 times pi/4 e10, one mpy). one rounding (pack). x = 0 (t = 0, swapped):
* +-pi/2; y = 0: 0 (x > 0) or +-pi (x < 0, the sign of y's zero); both 0: hlt 0105.
as21 stu t20 ; y
. rau 1420
. stu t21 ; x
. nzu cs2 .
. rau t20
. nzu cs2 . ; x = 0 alone: pi/2 below
. hlt 0105 xatn2 ; both zero
cs2 ram t20
. rau 8002
. stu t22 ; a = |y|
. ram t21
. rau 8002
. stu t23 ; b = |x|
. fsb t22 ; b - a
. bmi csw .
. ldd zero
. std t27 cs3 ; no swap
csw ldd one
. std t27 ; swap
. ral t22
. aup t23
. stu t22
. stl t23 ; n = b, d = a
cs3 ral t22 ; n
. srt 0002
. slt 0002
. stl t24 ; mn e2
. ral t23 ; d
. srt 0002
. slt 0002
. stl t25 ; md e2
. ral t23
. slo t22
. slo t25
. alo t24
. stl t26 ; cd - cn
. ral t24
. slo t25
. bmi cq1 . ; mn < md
. ral t26
. alo nine
. stl t26 ; e = cd-cn+9
. rau t24
. srt 0001 cq2
cq1 ral t26
. alo ten
. stl t26 ; e = cd-cn+10
. rau t24
cq2 dvr t25 ; q = t 10**e
. stl t24
. ral t26
. raa 8002
. sxa 0010 ; a = e-10
. ral zero
. stl t25 ; k4 = 0
. ral t24
. bma cred . ; e = 9: t = 1
. nza csh . ; e > 10: t < 0.1
. slo ctp8
. bmi cs4a . ; t < tan(pi/8)
. ral t24
. srt 0001 cred ; t e9
cred stl t22 ; t e9
. alo ten9
. stl t23 ; 1 + t
. ral t22
. slo ten9 ; t - 1
. rau 8002
. dvr t23 ; v e10
. stl t22
. ral one
. stl t25 cp ; k4 = 1
csh sxa 0010
. bma csh1 .
. ral zero cs4 ; t e10 = 0
csh1 axa 0010
. srt 0000/a cs4 ; t e10
cs4a ral t24
cs4 stl t22 ; x = t e10
cp rau t22
. mpy t22
. stu hz ; z e10
. raa 1526
. rab 0005
. ldd cr2 hor
cr2 stu t23 ; z p
. mpy t22
. aup t22
. stu t22 ; w = x (1 + z p)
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
. nze cfx . ; k4 > 0
. rau t23 ; relative:
. mpy t24
. aup t24
. stu t22 ; q (1 + z p)
. nzu cfr cuf ; y = 0: 0
cfr ral sixty
. slo t26 ; c = 60-e
. slo one
. bmi cuf .
. alo one
. stl pkc cnm
cfx rau t25
. mpy cpi4 ; k4 pi/4 e10
. alo t22 ; + w
. srt 0001
. stl t22 ; theta e9
. ral s51
. stl pkc
cnm ral t22
. slo ten9
. bmi crs . ; < 1e9
. ral t22 crp
crs ral pkc
. slo one
. stl pkc
. ral t22
. slt 0001
crp ldd crq pack
crq stu t22
. ral t20
. bmi cneg . ; sign of y
. rau t22 xatn2
cneg rsu t22 xatn2
cuf rau zero xatn2 ; underflow
ctp8 = +4142135624 ; tan(pi/8)
cpi4 = +7853981634 ; pi/4 e10
ten9 = +1000000000
c2 = +0000000002
c4 = +0000000004
1521 = -3333333328 ; atan fit p(z)
1522 = +1999997726
1523 = -1428415119
1524 = +1107136502
1525 = -0862467615
1526 = +0504813851 ; top
