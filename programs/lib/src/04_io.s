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
pcvl1 stu t0 ; value
. ral pcp
. raa 8002 ; a = pointer
. alo one
. stl pcp
. rau t0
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
