* part 7: pow(x, y) = x**y = exp(y ln x): x upper, y in arg2 (1420). log and
* exp are entered internally (their exit words pointed back here); y ln x is
* one fmp, so the relative error grows with |y ln x| (docs/runtime.md).
* x = 0: 0 if y > 0; x < 0, or x = 0 with y <= 0, or y ln x > 112.82666:
* hlt 0108.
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
pwr1 fmp 1420 ; w = y ln x
. stu t21
. fsb exmax
. bmi pw2 .
. nzu pwer pw2 ; overflow
pw2 ldd pwj2
. std xexp
. rau t21 exp1 ; exp w
pwj2 nop 0000 xpow
pwer hlt 0108 xpow
