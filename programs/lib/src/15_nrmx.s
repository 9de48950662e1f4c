* part 1c: the helper nrmx.
*
* nrmx (internal): acc = v > 0 (20 digits). returns upper = v shifted left
* until digit 10 is non-zero, lower 0, nxk = the number of shifts (0-19).
nrmx std nxx
. nzu nx1 .
. slt 0009 ; upper 0: shift 10
. slt 0001
. ldd ten
. std nxb nx2
nx1 ldd zero
. std nxb nx2
nx2 sct 0000
. stu nxy
. slt 0008
. ral 8002
. srt 0008 ; sct count
. alo nxb
. stl nxk
. rau nxy nxx
