. blr 1425 1434 ; tables
. blr 1488 1493
* exp: e**x. y = x log10(e) is formed exactly enough in fixed point: the 8-digit
* mantissa (as 10 digits) times log10(e) = 0.4342944819 (mpy, 20 digits) shifted right 60-c
* places gives y e10; adding 60 e10 makes it positive: upper = n+60 with n =
* floor(y), lower = f e10, f in [0,1). j = first digit of f, u = the other nine
* digits (e10). 10**f = t(j) (1 + q(u)), t(j) = 10**(j/10)/10 (table 1425-1434,
* 10 digits) and q(u) = 10**(u/10) - 1 = u p(u), p a degree-5 chebyshev fit
* (error 4e-12). y = t(j) (1+q) in [0.1,1) e10 is packed with c = n+51.
* x > 112.82666 (result >= 1e49): hlt 0106. x < -117.43183: +0 (underflow).
* |x| < 1e-9: 1.0.
exp1 stu t0
. fsb exmax ; x - xmax
. bmi exa .
. nzu exer . ; x > xmax
exa rau t0
. fsb exmin ; x - xmin
. bmi exun . ; underflow
. rau t0
. srt 0002 ; upper +-m
. stu t1
. ram 8002
. srt 0008 ; lower c
. stl t3
. rau t1
. slt 0002
. stu t1 ; +-m e2 (10 digits)
. ral t3 exq
exq rsa 8002 ; t1 = 10-digit mantissa, lower = c (pow enters here)
. axa 0060 ; a = 60-c
. sxa 0019
. bma exb . ; c > 41
. rau fone xexp ; tiny x: 1.0
exb axa 0009 ; a = 50-c
. rau t1
. mpy exl ; m log10 e
exm bma exc . ; shift < 10 (pow enters here)
. srd 0000 ; shift 10
. srt 0000/a exd ; and 50-c more
exc axa 0010 ; a = 60-c
. srt 0000/a exd
exd aup sixty ; (y+60) e10
. stu t3 ; n+60
. ral 8002 ; f e10
. slt 0001 ; upper j, lower u
. stl hz ; u
. stu t2 ; j
. raa 1493 ; p(u) in 1488-1493
. rab 0005
. ldd exr0 hor ; q = u p(u)
exr0 stu t4
. ral t2
. raa 8002 ; a = j
. rau t4
. mpy 1425/a ; q t(j)
. rau 8003
. aup 1425/a ; y = t(j)(1+q)
. stu t4
. ral t3
. slo nine
. stl pkc ; c = n+51
. ral t4
. ldd exr pack
exr nop 0000 xexp
exun rau zero xexp ; underflow: 0
exer hlt 0106 xexp ; overflow
exmax = +1128266653 ; 112.82666
exmin = -1174318353 ; -117.43183
exl = +4342944819 ; log10 e
1488 = +2302585093 ; p(u) coeffs,
1489 = +0265094908 ; chebyshev fit
1490 = +0020346756 ; of (10**(u/10)
1491 = +0001171384 ; -1)/u, 0..1
1492 = +0000053691
1493 = +0000002286 ; degree 5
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
