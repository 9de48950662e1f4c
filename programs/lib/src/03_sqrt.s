. blr 1421 1424 ; tables
* sqrt: x = 0.m x 10**(c-50). n = m x 10**8 (c even) or m x 10**7 (c odd), so
* sqrt(x) = sqrt(n) x 10**(c'-58) with c' = (c+51) div 2, sqrt(n) in [1e7,1e8).
* y0 = alpha + beta m (8% max error; alpha, beta by parity in 1421-1424),
* three integer newton steps y = (y + n div y) div 2 (dvr), then the exact
* rounding test on d = n - y*y: d > y -> y+1, d <= -y -> y-1. result is the
* correctly rounded root. x < 0: hlt 0102. zero (or -0) gives +0.
sqrt1 nzu sq1 . ; zero
. ral zero xsqrt ; +0
sq1 bmi sqer . ; x < 0
. srt 0002 ; upper m
. stu t0
. ram 8002
. srt 0008 ; lower c
. alo s51
. stl t1 ; c+51
. rau five
. mpy t1 ; 5(c+51)
. srt 0001 ; c' = (c+51)/2
. stl t2
. raa 8002 ; a = c'
. axa 8002 ; a = 2c'
. ral t1
. sxa 8002 ; a = 2c'-c-51
. axa 0003 ; a = 2 or 3
. rau t0
. srt 0000/a ; acc = n
. stu t3
. stl t4
. rau 1421/a ; beta
. mpy t0 ; beta m
. rau 8003
. aup 1419/a ; + alpha
. stu t5 ; y0
. rab 0003 ; 3 steps
sqlp rau t3
. alo t4 ; acc = n
. dvr t5 ; n div y
. alo t5
. stl t1 ; y + n/y
. rau five
. mpy t1
. srt 0001 ; half
. stl t5
. sxb 0001
. nzb sqlp . ; loop
. rau t5
. mpy t5 ; y*y
. slo t4
. sup t3 ; y*y - n = -d
. alo t5 ; y - d
. bmi squp . ; d > y
. slo t5
. slo t5 ; -y - d
. bmi sqok . ; d > -y
. ral t5 ; d <= -y
. slo one sqpk ; y-1
squp ral t5
. alo one sqpk ; y+1
sqok ral t5 sqpk
sqpk slt 0002 ; y x 100
. alo t2 ; + char
. rau 8002 xsqrt
sqer hlt 0102 xsqrt ; x < 0
1421 = +0026000000 ; alpha c even
1422 = +0008216000 ; alpha c odd
1423 = +8200000000 ; beta c even
1424 = +2600000000 ; beta c odd
