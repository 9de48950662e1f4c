* part 4: tan. trig (08_trig) reduces x as for sin and comes here with r, z,
* rm, c(r) and k: both kernels give s = sin r and c = cos r to 10 digits;
* tan x = s/c (k even) or -c/s (k odd) by a 10-digit fixed-point division of
* the mantissas (mdiv), rounded once. |x| > 1e6: hlt 0104.
tan1 ldd zero
. std t0 ; offset 0
. ldd one
. std t27 trig ; tan mode
tnmn ldd tnr1 ksin
tnr1 ldd t21
. std t23 ; ys
. ldd pkc
. std t24 ; cs
. ldd tnr2 kcos
tnr2 ral t4 ; parity of k
. alo k4m
. stl t19
. rau half
. mpy t19
. ral 8002
. nze tnod .
. ral t13 ; even: s/c
. stl t20
. ldd t21
. std t25 ; yc
. ldd pkc
. std t26 tndv ; cc
tnod rsl t13 ; odd: -c/s
. stl t20
. ldd t23
. std t25 ; ys as divisor
. ldd t24
. std t26
. ldd t21
. std t23 ; yc as dividend
. ldd pkc
. std t24 tndv
tndv ldd tndr mdiv
tndr nop 0000 tgfr
half = +5000000000 ; 0.5
