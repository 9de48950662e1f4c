* tan: sin x and cos x by two passes through trig (the exit word is pointed
* at the tan code in between), then fdv. |x| > 1e6: hlt 0104.
tan1 stu t23
. rau tgmax
. fsm t23
. bmi tner .
. ldd tgex
. std t24 ; caller's return
. ldd tnj1
. std tgex
. ldd zero
. std t0
. rau t23 trig ; sin x
tnj1 nop 0000 tnr1
tnr1 stu t25
. ldd tnj2
. std tgex
. ldd one
. std t0
. rau t23 trig ; cos x
tnj2 nop 0000 tnr2
tnr2 stu t26
. ldd t24
. std tgex
. rau t25
. fdv t26 tgex ; sin/cos
tner hlt 0104 tgex
