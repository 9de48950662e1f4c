* part 1b: the helper norm.
*
* norm (internal): acc (20 digits) = v > 0, 1e8 <= v < 1e19, standing for
* v x 10**(nmb-70). returns the rounded float in the upper acc, lower 0:
* slt 1, sct (k shifts), c = nmb-1-k, pack. call: ldd ret / norm.
norm std nmx
. slt 0001 ; v x 10
. sct 0000 ; normalise
. stu nmy ; 10 digits
. stl nml ; and the next 8 (pow)
. slt 0008
. ral 8002
. srt 0008 ; lower = k
. stl nmk
. ral nmb
. slo one
. slo nmk
. stl pkc ; c = nmb-1-k
. ral nmy
. ldd nmr pack
nmr nop 0000 nmx
