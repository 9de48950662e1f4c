* part 6: atan2(y, x) = arctan(y, x): y upper, x in arg2 (1420). t = |y|/|x|
* as a 10-digit mantissa quotient (dvr), then the arctan core; x < 0 gives
* pi - theta from the 20-digit theta (pi e10 in two words); the sign is y's.
* x = 0: +-pi/2; y = 0: 0 (x > 0) or pi (x < 0); both zero: hlt 0105.
atn21 stu t20 ; y
. rau 1420
. stu t21 ; x
. nzu an1 .
. rau t20 ; x = 0
. nzu an0 .
. hlt 0105 xatn2 ; both zero
an0 ral t20
. bmi an0n .
. rau fpi2 xatn2 ; pi/2
an0n rsu fpi2 xatn2
an1 rau t20
. nzu an2 .
. rau t21 ; y = 0
. bmi anpi .
. rau zero xatn2
anpi rau fpi xatn2 ; pi
an2 srt 0002 ; y mantissa, char
. stu t22
. ram 8002
. srt 0008
. stl t24 ; cy
. ram t22
. slt 0002
. stl t23 ; |my| e2
. rau t21
. srt 0002
. stu t22
. ram 8002
. srt 0008
. stl t25 ; cx
. ram t22
. slt 0002
. stl t22 ; |mx| e2
. ral t24
. slo t25
. alo fifty
. stl t24 ; ct = cy-cx+50
. ral t23
. slo t22
. bmi an3 .
. ral t24 ; ym >= xm
. alo one
. stl t24
. rau t23
. srt 0001 an4
an3 rau t23
an4 dvr t22 ; tm
. stl t23
. ldd anr1 atc
anr1 stu t22 ; theta packed
. rau t21
. bmi an5 . ; x < 0
. ral t20 ; x > 0: +-theta
. bmi an6 .
. rau t22 xatn2
an6 rsu t22 xatn2
an5 rau three ; pi - theta
. alo pil
. slo t27
. sup t26
. ldd anr2 norm
anr2 stu t22
. ral t20
. bmi an6 .
. rau t22 xatn2
three = +0000000003
pil = +1415926536 ; pi - 3, e10
fpi = +3141592751 ; pi
fpi2 = +1570796351 ; pi/2
fifty = +0000000050
