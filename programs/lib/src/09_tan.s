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
* mdiv (internal): 0.t23 x 10**(t24-50) / 0.t25 x 10**(t26-50), both 10-digit
* normalised positive; 10-digit quotient (dvr), packed: upper = result.
mdiv std mdx
. ral t24
. slo t26
. alo fifty
. stl pkc ; cn-cd+50
. ral t23
. slo t25
. bmi md1 . ; yn < yd
. ral pkc
. alo one
. stl pkc
. rau t23
. srt 0001 md2
md1 rau t23
md2 dvr t25 ; quotient
. ldd mdr pack
mdr nop 0000 mdx
half = +5000000000 ; 0.5
fifty = +0000000050
