* float: integer n (lower acc) to floating (upper). |n| is normalised by sct
* (k shifts), c = 60-k, rounded to 8 digits by pack, then the sign of n.
flot1 nze fl2 . ; n = 0
. ral zero xflot ; +0.0
fl2 stl t0 ; n
. ram t0 ; lower |n|
. rau 8002 ; upper |n|
. sct 0000 ; lower = k
. stu t1 ; normalised
. stl t2
. ral sixty
. slo t2
. stl pkc ; c = 60-k
. ral t1
. ldd flr pack
flr stu t3 ; |float|
. ral t0
. bmi fln . ; n < 0
. rau t3 xflot
fln rsu t3 xflot
