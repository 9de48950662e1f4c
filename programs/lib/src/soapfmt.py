#!/usr/bin/env python3
"""Turn the compact library sources (programs/lib/src/*.s) into SOAP II card images
(programs/lib/*.soap).

Compact line forms (fields separated by blanks; '.' = blank field):
  * text                      type-1 comment card (text in columns 43-80)
  loc op d i ; remark         instruction; op = SOAP mnemonic or 2 digits; d, i = symbol,
                              4-digit absolute address, or '.'; 'x/a' puts tag a/b/c on a field
  loc = +dddddddddd ; remark  a 10-digit constant (numeric op), sign + or -
  . blr d i ; remark          pseudo-ops (blr, equ, syn, reg, hed ...)
Everything is lower-cased (an upper-case A-I on a card makes SOAP treat it as a load card).
"""
import sys, re

def addr(f):
    if f == '.':
        return '     ', ' '
    tag = ' '
    if '/' in f:
        f, tag = f.split('/')
    if re.fullmatch(r'\d{4}', f):
        return ' ' + f, tag
    if len(f) > 5:
        raise SystemExit(f'symbol too long: {f}')
    if re.fullmatch(r'[a-z]\d{4}', f):
        raise SystemExit(f'symbol looks regional: {f}')
    return f.ljust(5), tag

def card(t, sign, loc, op, d, dt, i, it, rem):
    s = ' ' * 40 + t + sign + loc + op + d + dt + i + it + rem.ljust(10)[:10]
    return s.rstrip()

def line(l, n):
    l = l.rstrip('\n')
    if not l.strip():
        return None
    if l.lstrip().startswith('*'):
        import textwrap
        text = l.lstrip()[1:].strip().lower()
        return [(' ' * 40 + '1 ' + t).rstrip() for t in (textwrap.wrap(text, 30) or [''])]
    rem = ''
    if ';' in l:
        l, rem = l.split(';', 1)
        rem = rem.strip()
    parts = l.split()
    loc = '     ' if parts[0] == '.' else addr(parts[0])[0]
    if parts[1] == '=':
        v = parts[2]
        sign = '-' if v[0] == '-' else ' '
        v = v.lstrip('+-')
        if not re.fullmatch(r'\d{10}', v):
            raise SystemExit(f'line {n}: bad constant {v}')
        return card(' ', sign, loc, ' ' + v[0:2], ' ' + v[2:6], ' ', ' ' + v[6:10], ' ', rem.lower())
    op = parts[1]
    if re.fullmatch(r'\d\d', op):
        op = ' ' + op
    d, dt = addr(parts[2]) if len(parts) > 2 else ('     ', ' ')
    i, it = addr(parts[3]) if len(parts) > 3 else ('     ', ' ')
    return card(' ', ' ', loc, op.ljust(3), d, dt, i, it, rem.lower())

def link(cards):
    # SOAP II gives a labelled card its own word: an instruction with a blank I followed by a
    # labelled card must name that label as its I, or control would go elsewhere.
    ins = [k for k, c in enumerate(cards) if len(c) > 41 and c[40] == ' ' and c[47:50].strip() not in ('', 'blr', 'equ', 'syn', 'reg', 'hed')]
    for a, b in zip(ins, ins[1:]):
        ca, cb = cards[a], cards[b].ljust(72)
        ca = ca.ljust(72)
        const = cb[47] == ' '
        label = cb[42:47]
        blank_i = ca[56:61].strip() == ''
        if ca[47] == ' ':
            continue  # a constant
        if blank_i and label.strip():
            if const:
                raise SystemExit(f'instruction falls into a constant: {ca.strip()}')
            cards[a] = (ca[:56] + label + ca[61:]).rstrip()
        elif not blank_i and not label.strip():
            raise SystemExit(f'unlabelled card after a transfer: {cb.strip()}')
    return cards

def main():
    for path in sys.argv[1:]:
        out = []
        lines = []
        for l in open(path):
            if l.lstrip().startswith('*') and lines and lines[-1].lstrip().startswith('*') and l.strip() != '*':
                lines[-1] = lines[-1].rstrip('\n') + ' ' + l.lstrip()[1:]
            else:
                lines.append(l)
        for n, l in enumerate(lines, 1):
            c = line(l.lower() if not l.lstrip().startswith('*') else l, n)
            for c in ([] if c is None else c if isinstance(c, list) else [c]):
                if re.search(r'[A-I?&]', c):
                    raise SystemExit(f'{path}:{n}: upper case A-I, ? or & (12-punch: a load card)')
                out.append(c)
        import os; dst = os.path.join(os.path.dirname(os.path.abspath(path)), '..', os.path.basename(path)[:-2] + '.soap')
        open(dst, 'w').write('\n'.join(link(out)) + '\n')

main()
