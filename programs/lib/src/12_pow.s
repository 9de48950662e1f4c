* part 7: pow(x, y) = x**y = exp(y ln x): x upper, y in arg2 (1420). log and
* exp are entered internally (their exit words pointed back here). ln x is
* taken with 18 digits from norm's last 20-digit value (nmy, nml) and
* characteristic (pkc): ln x good to about 3e-10 absolute. y's mantissa times it gives
* w = y ln x as a 20-digit product w'; y' = w' log10 e (log10 e in two words) is
* shifted right s = 110-cy-cl places inside exp (entered at exm) to y e10, so w
* carries about 1e-17 relative instead of 1e-10. x = 0: 0 if y > 0. x < 0, or x = 0 with y <= 0, or
* y ln x > 112.82666: hlt 0108. y ln x < -117.43183: 0.
pow1 stu t20 ; x
. nzu pw1 .
. rau 1420 ; x = 0
. bmi pwer .
. nzu pw0 pwer
pw0 rau zero xpow ; 0**y = 0
pw1 bmi pwer . ; x < 0
. ldd pwj1
. std xlog
. rau t20 log1 ; ln x
pwj1 nop 0000 pwr1
pwr1 stu t22 ; ln x packed
. nzu pw3 .
. rau fone xpow ; x = 1
pw3 fmp 1420 ; w, 8 digits
. stu t21
. fsb exmax
. bmi pw2 .
. nzu pwer pw2 ; overflow
pw2 rau t21
. fsb exmin
. bmi pw0 . ; underflow: 0
. rau 1420 ; y
. srt 0002
. stu t20 ; +-my
. ram 8002
. srt 0008 ; lower cy
. alo pkc
. slo c110 ; cy+cl-110 = -s
. rsa 8002 ; a = s, y e10 = y' / 10**s
. sxa 0020
. bma pw6 .
. rau fone xpow ; |w| < 1e-9: 1.0
pw6 axa 0010 ; a = s-10
. ldd pwj2
. std xexp
. ram t20
. rau 8002
. stu t24 ; |my|
. ral t21
. bmi pw4 . ; w < 0
. rau t24 pw5
pw4 rsu t24 pw5
pw5 stu t24 ; my, sign of w
. mpy nml
. stu t25
. rau t24
. mpy nmy ; my x ln x (18 digits)
. alo t25 ; + my x lower digits
. slt 0002 ; w' = w 10**(120-cy-cl)
. stu t24
. stl t25
. rau t25
. mpy exl ; low x log10 e
. stu t26
. rau t24
. mpy exll ; high x log10 e low part
. stu t27
. rau t24
. mpy exl ; high x log10 e
. alo t26
. alo t27 exm ; y' = w' log10 e; exp: shift, table
pwj2 nop 0000 xpow
pwer hlt 0108 xpow
c110 = +0000000110
exll = +0325182765 ; log10 e e20 low
