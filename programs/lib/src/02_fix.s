* fix: floating (upper) to integer (lower), truncated toward zero, upper 0.
* m is shifted right by 68-c places (8 fixed + 60-c via index a). c > 60
* (|x| >= 1e10) is a domain error: hlt 0101. c < 51 gives 0.
fix1 srt 0002 ; upper m
. stu t0 ; signed m
. ram 8002 ; lower c e8
. srt 0008 ; lower c
. rsa 8002 ; a = -c
. axa 0060 ; a = 60-c
. bma fxer . ; |x| >= 1e10
. sxa 0010
. bma fx2 . ; 60-c < 10
. ral zero xfix ; |x| < 1: 0
fx2 axa 0010 ; a = 60-c
. rau t0 ; m e10
. srt 0008
. srt 0000/a xfix ; m e(c-58)
fxer hlt 0101 xfix ; |x|>=1e10
