* ibm 650 mac runtime library, soap ii source. part 0: what every selection of
* routines needs (the runtime crate puts the reservation of the program area
* and the transfer vector in front of it). the library owns drum 1000-1999: transfer vector 1000-1015 in
* routine order, arg2 at 1420, tables 1421-1449, read band 1951-1960, punch band
* 1977-1986. call: ldd ret / entry; the vector word stores the caller's next
* instruction (dist) in the routine's exit word and the routine returns by going
* there. float results in the upper acc with the lower acc zero. index c is not
* used. domain errors stop with hlt whose d address is the error code.
. blr 1951 1960 ; read band
. blr 1977 1986 ; punch band
* temporaries and exit words live in the immediate-access storage (653 ias,
* 9000-9059): no drum latency, and no drum words of the small library area.
. equ t0 9000
. equ t1 9001
. equ t2 9002
. equ t3 9003
. equ t4 9004
. equ t5 9005
. equ t6 9006
. equ t7 9007
. equ t8 9008
. equ t9 9009
. equ t10 9010
. equ t11 9011
. equ t12 9012
. equ t13 9013
. equ t14 9014
. equ t15 9015
. equ t16 9016
. equ t17 9017
. equ t18 9018
. equ t19 9019
. equ t20 9020
. equ t21 9021
. equ t22 9022
. equ t23 9023
. equ t24 9024
. equ t25 9025
. equ t26 9026
. equ t27 9027
* nml (norm's lower digits, for pow) shares t15, which only sin/cos/tan use (they
* never call norm).
. equ nml 9015
. equ pcp 9028
. equ hz 9029
. equ pkc 9030
. equ pkx 9031
. equ hrx 9032
. equ nmb 9033
. equ nmk 9034
. equ nmx 9035
. equ nmy 9036
. equ nxb 9037
. equ nxk 9038
. equ nxx 9039
. equ nxy 9040
. equ ksx 9041
. equ kcx 9042
. equ lgax 9043
. equ pcx 9044
. equ xflot 9045
. equ xfix 9046
. equ xsqrt 9047
. equ tgex 9048
. equ xatan 9049
. equ xatn2 9050
. equ xexp 9051
. equ xlog 9052
. equ xpow 9053
. equ xrdnw 9054
. equ xrdvl 9055
. equ xpcvl 9056
. equ xpcnd 9057
. equ xprnw 9058
. equ pbase 9059
* constants shared by all routines
zero = +0000000000 ; 0
one = +0000000001 ; 1
five = +0000000005 ; 5
eight = +0000000008 ; 8
sixty = +0000000060 ; 60
s51 = +0000000051 ; 51
fone = +1000000051 ; 1.0
ten = +0000000010
mone = -0000000001
nine = +0000000009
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
* hor (internal): horner's rule in fixed point e10. index a = address of the
* highest coefficient, b = number of further coefficients (at a-1, a-2, ...,
* the constant term lowest), hz = z e10. returns upper = z p(z), lower 0.
hor std hrx
. rau 0000/a ; top coefficient
hrl sxa 0001
. mpy hz
. rau 8003
. aup 0000/a ; p = p z + c
. sxb 0001
. nzb hrl .
. mpy hz
. rau 8003 hrx ; z p(z)
