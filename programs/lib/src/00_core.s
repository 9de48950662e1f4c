* ibm 650 mac runtime library, soap ii source (part 1: vector, pack, float, fix,
* sqrt, card i/o). the library owns drum 1400-1999: transfer vector 1400-1415 in
* routine order, arg2 at 1420, tables 1421-1449, read band 1951-1960, punch band
* 1977-1986. call: ldd ret / entry; the vector word stores the caller's next
* instruction (dist) in the routine's exit word and the routine returns by going
* there. float results in the upper acc with the lower acc zero. index c is not
* used. domain errors stop with hlt whose d address is the error code.
. blr 0000 1399 ; program
. blr 1400 1471 ; vect,tables
. blr 1951 1960 ; read band
. blr 1977 1986 ; punch band
1400 std xflot flot1 ; float
1401 std xfix fix1 ; fix
1402 std xsqrt sqrt1 ; sqrt
1403 std xsin sin1 ; sin
1404 std xcos cos1 ; cos
1405 std xtan tan1 ; tan
1406 std xatan atan1 ; arctan
1407 std xatn2 atn21 ; atan2
1408 std xexp exp1 ; exp
1409 std xlog log1 ; log
1410 std xpow pow1 ; pow
1411 std xrdnw rdnw1 ; rdnew
1412 std xrdvl rdvl1 ; rdval
1413 std xpcvl pcvl1 ; pcval
1414 std xpcnd pcnd1 ; pcend
1415 std xprnw prnw1 ; prnew
* constants shared by all routines
zero = +0000000000 ; 0
one = +0000000001 ; 1
five = +0000000005 ; 5
eight = +0000000008 ; 8
sixty = +0000000060 ; 60
s51 = +0000000051 ; 51
fone = +1000000051 ; 1.0
*
* pack (internal): lower acc = y, 1e9 <= y < 1e10, upper acc 0, pkc = a
* characteristic. returns upper = 0.yyyyyyyy x 10**(pkc-50), the mantissa
* rounded half up from the 10 digits; a carry (y >= 9999999950) gives
* 0.1 x 10**(pkc+1-50). lower acc 0. call: ldd ret / pack.
pack std pkx ; return
. srd 0002 ; round to 8
. slt 0002 ; mant x 100
. nzu pkcy . ; carry out
. alo pkc ; + char
. rau 8002 pkx ; to upper
pkcy ral pkc ; carry:
. alo pkone ; 0.1, c+1
. rau 8002 pkx
pkone = +1000000001
*
* float: integer n (lower acc) to floating (upper). |n| is normalised by sct
* (k shifts), c = 60-k, rounded to 8 digits by pack, then the sign of n.
flot1 nze fl2 . ; n = 0
. ral zero xflot ; +0.0
fl2 stl flt ; n
. ram flt ; lower |n|
. rau 8002 ; upper |n|
. sct 0000 ; lower = k
. stu flu ; normalised
. stl flk
. ral sixty
. slo flk
. stl pkc ; c = 60-k
. ral flu
. ldd flr pack
flr stu flw ; |float|
. ral flt
. bmi fln . ; n < 0
. rau flw xflot
fln rsu flw xflot
*
* fix: floating (upper) to integer (lower), truncated toward zero, upper 0.
* m is shifted right by 68-c places (8 fixed + 60-c via index a). c > 60
* (|x| >= 1e10) is a domain error: hlt 0101. c < 51 gives 0.
fix1 srt 0002 ; upper m
. stu fxm ; signed m
. ram 8002 ; lower c e8
. srt 0008 ; lower c
. rsa 8002 ; a = -c
. axa 0060 ; a = 60-c
. bma fxer . ; |x| >= 1e10
. sxa 0010
. bma fx2 . ; 60-c < 10
. ral zero xfix ; |x| < 1: 0
fx2 axa 0010 ; a = 60-c
. rau fxm ; m e10
. srt 0008
. srt 0000/a xfix ; m e(c-58)
fxer hlt 0101 xfix ; |x|>=1e10
*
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
. stu sqm
. ram 8002
. srt 0008 ; lower c
. alo s51
. stl sqt ; c+51
. rau five
. mpy sqt ; 5(c+51)
. srt 0001 ; c' = (c+51)/2
. stl sqc
. raa 8002 ; a = c'
. axa 8002 ; a = 2c'
. ral sqt
. sxa 8002 ; a = 2c'-c-51
. axa 0003 ; a = 2 or 3
. rau sqm
. srt 0000/a ; acc = n
. stu sqnh
. stl sqnl
. rau 1421/a ; beta
. mpy sqm ; beta m
. rau 8003
. aup 1419/a ; + alpha
. stu sqy ; y0
. rab 0003 ; 3 steps
sqlp rau sqnh
. alo sqnl ; acc = n
. dvr sqy ; n div y
. alo sqy
. stl sqt ; y + n/y
. rau five
. mpy sqt
. srt 0001 ; half
. stl sqy
. sxb 0001
. nzb sqlp . ; loop
. rau sqy
. mpy sqy ; y*y
. slo sqnl
. sup sqnh ; y*y - n = -d
. alo sqy ; y - d
. bmi squp . ; d > y
. slo sqy
. slo sqy ; -y - d
. bmi sqok . ; d > -y
. ral sqy ; d <= -y
. slo one sqpk ; y-1
squp ral sqy
. alo one sqpk ; y+1
sqok ral sqy sqpk
sqpk slt 0002 ; y x 100
. alo sqc ; + char
. rau 8002 xsqrt
sqer hlt 0102 xsqrt ; x < 0
1421 = +0026000000 ; alpha c even
1422 = +0008216000 ; alpha c odd
1423 = +8200000000 ; beta c even
1424 = +2600000000 ; beta c odd
*
* card i/o. rdnew marks the card used up; rdval reads a card (rd 1951, 8word:
* words 1951-1958) when all 8 words are used, returns the next word
* normalised by fad zero (zero mantissa -> +0). pcval buffers the upper acc in
* 1977-1984 and punches (wr 1977) when 8 are buffered; pcend punches a partly
* filled card; prnew starts a print card: word 1 = the integer tag (lower acc)
* on every card of the statement, 7 values per card.
rdnw1 ral eight
. stl rdp xrdnw ; card used up
rdvl1 ral rdp
. slo eight
. bmi rdv2 . ; words left
. rd1 1951 . ; next card
. ral zero
. stl rdp rdv2 ; pointer 0
rdv2 ral rdp
. raa 8002 ; a = pointer
. alo one
. stl rdp
. rau 1951/a ; the word
. fad zero xrdvl ; normalise
rdp = +0000000008 ; read pointer
pcvl1 stu pcw ; value
. ral pcp
. raa 8002 ; a = pointer
. alo one
. stl pcp
. rau pcw
. stu 1977/a ; buffer it
. ral pcp
. slo eight
. bmi xpcvl . ; card full
. ldd pcvr pcout
pcvr nop 0000 xpcvl
pcnd1 ral pcp
. slo pbase ; beyond the tag
. nze pcn2 pcn3
pcn2 ldd pcnr pcout
pcnr nop 0000 pcn3
pcn3 rau zero ; punch mode,
. stu pbase ; empty buffer
. stu pcp
. stu 1977 xpcnd
prnw1 stl prtg ; tag
. stl 1977
. ral one
. stl pbase ; print mode
. stl pcp xprnw
* pcout (internal): punch 1977-1984, clear them, pointer := pbase (0 punch,
* 1 print) and in print mode put the tag back into word 1.
pcout std pcx
. wr1 1977 ; punch
. rau zero
. rab 0008
pcclr stu 1976/b ; clear
. sxb 0001
. nzb pcclr .
. ral pbase
. stl pcp
. nze pcot pcx ; print mode
pcot ral prtg
. stl 1977 pcx ; tag again
