* part 8b: compact arctan(x) = atan2(x, 1) (with 14_atanfp).
as11 ldd xatan ; arctan(x):
. std xatn2
. ldd fone
. std 1420 as21 ; = atan2(x, 1)
