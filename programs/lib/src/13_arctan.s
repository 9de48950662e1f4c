* part 5b: arctan(x): the core on |x|, then the sign of x.
atan1 nzu at1 .
. rau zero xatan ; atan 0 = 0
at1 stu t20
. srt 0002
. stu t21 ; signed m
. ram 8002
. srt 0008
. stl t24 ; ct
. ram t21
. slt 0002
. stl t23 ; tm
. ldd atr0 atc
atr0 stu t22 ; theta
. ral t20
. bmi at2 .
. rau t22 xatan
at2 rsu t22 xatan
