* part 7: pow(x, y) = x**y = exp(y ln x): x upper, y in arg2 (1420). log and
* exp are entered internally (their exit words pointed back here). ln x is
* taken with 10 digits from norm's last mantissa (nmy) and characteristic
* (pkc), multiplied by y's mantissa (18 digits, nrmx to 10), and exp is entered
* after its own unpacking (exq) with that 10-digit w, so w = y ln x is good to
* about 1e-10 relative. x = 0: 0 if y > 0. x < 0, or x = 0 with y <= 0, or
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
. srt 0008
. stl t23 ; cy
. ram t20
. rau 8002 ; |my|
. mpy nmy ; |my| x ln mantissa
. ldd pwr2 nrmx
pwr2 stu t1 ; |w| 10 digits
. ral t21
. bmi pw4 . ; w < 0
. ral t23 pw5
pw4 rsu t1
. stu t1
. ral t23 pw5
pw5 alo pkc
. slo c48
. slo nxk ; c(w) = cy+cl-48-k
. ldd pwj2
. std xexp
. ral 8002 exq ; exp
pwj2 nop 0000 xpow
pwer hlt 0108 xpow
c48 = +0000000048
