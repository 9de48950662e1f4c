//! Unit tests of the instruction cycle on small hand-made programs.

use super::*;

fn w(s: &str) -> Word {
    s.parse().unwrap()
}

/// A 2K machine with `program` (address, word) loaded and AR at `start`.
fn machine(config: Config, program: &[(u16, &str)], start: u16) -> Machine {
    let mut m = Machine::new(config);
    for &(a, word) in program {
        assert!(m.write(a, w(word)));
    }
    m.set_ar(start);
    m
}

#[test]
fn timing_examples_of_section_3_2() {
    for (hlt_at, expect) in [(7u16, 57u64), (8, 58), (6, 106)] {
        let ia = format!("60005000{hlt_at:02}");
        let mut m = machine(Config::default(), &[(0, &ia), (hlt_at, "0100000000")], 0);
        let r = m.go(100);
        assert_eq!(r.stop.kind, StopKind::Programmed);
        assert_eq!(r.word_times, expect, "HLT at {hlt_at}");
    }
    for (da, expect) in [(20u16, 71u64), (2, 121)] {
        let stl = format!("2000{da:02}0021");
        let mut m = machine(Config::default(), &[(0, &stl), (21, "0100000000")], 0);
        let r = m.go(100);
        assert_eq!(r.stop.kind, StopKind::Programmed);
        assert_eq!(r.word_times, expect, "STL {da}");
    }
}
