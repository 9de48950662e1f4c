//! The 652 control unit: 727 tape ops and 355 RAMAC ops, their indicators, error paths and
//! interlock timing. Expected values come from MACHINE.md §2.11/§3.4 and the rules of
//! docs/machine.md ("The 652"), worked out by hand in the comments — never from this emulator's
//! own output.

use biquinary::Word;
use isa::TapeOp;
use machine::media::TapeRecord;
use machine::{Config, DiskImage, Machine, RunReport, StopKind, TapeImage, TapeIndicator};

fn w(s: &str) -> Word {
    s.parse().unwrap()
}

fn ins(op: u8, da: u16, ia: u16) -> Word {
    Word::instruction(op, da, ia)
}

fn config(timing: bool) -> Config {
    Config {
        storage_unit: true,
        control_unit: true,
        timing,
        ..Config::default()
    }
}

/// A machine with `prog` (address, word) loaded, AR at the first address.
fn machine(timing: bool, prog: &[(u16, Word)]) -> Machine {
    let mut m = Machine::new(config(timing));
    for &(a, x) in prog {
        assert!(m.write(a, x), "write {a}");
    }
    m.set_ar(prog[0].0);
    m
}

fn data(s: &str) -> TapeRecord {
    TapeRecord::Data {
        bytes: s.as_bytes().to_vec(),
        error: false,
    }
}

fn reel(records: &[TapeRecord]) -> TapeImage {
    TapeImage::from_records(records)
}

fn halted_at(r: &RunReport, ic: u16) {
    assert_eq!(r.stop.kind, StopKind::Programmed, "{}", r.stop);
    assert_eq!(r.stop.ic, ic, "{}", r.stop);
}

fn ias(m: &Machine, a: u16) -> Word {
    m.read(a).unwrap()
}

/// `n` numeric words as a tape record: word k is k (the sign over-punched: `A` = +1, ...).
fn numeric_record(n: usize, first: u64) -> String {
    (0..n as u64)
        .map(|k| {
            let v = first + k;
            let d = (v % 10) as u8;
            format!(
                "{:09}{}",
                v / 10,
                if d == 0 { '?' } else { (b'A' + d - 1) as char }
            )
        })
        .collect()
}

// ---------------------------------------------------------------- tape: transfers

#[test]
fn wtn_rwd_rtn_round_trip_through_the_ias() {
    // SET 9050; WTN 8012; RWD 8012 | SET 9050; RTN 8012; HLT
    let prog = [
        (0u16, ins(27, 9050, 1)),
        (1, ins(6, 8012, 2)),
        (2, ins(55, 8012, 3)),
        (3, ins(27, 9050, 4)),
        (4, ins(4, 8012, 5)),
        (5, ins(1, 0, 0)),
    ];
    let mut m = machine(true, &prog);
    m.attach_tape(2, TapeImage::new(), false);
    m.write(9050, w("-3"));
    m.write(9051, w("1000000001"));
    m.write(9059, Word::MINUS_ZERO);
    let r = m.go(3);
    assert_eq!(r.instructions, 3);
    // ten characters a word, the sign over-punched on the last: −3 → `L`, +1 → `A`, +0 → `?`,
    // −0 → `!`
    let expect = format!("000000000L100000000A{}000000000!", "000000000?".repeat(7));
    assert_eq!(m.tape(2).unwrap().records(), vec![data(&expect)]);
    assert_eq!(m.ias_ring(), 0, "WTN leaves the ring at 0");
    for k in 0..10 {
        m.write(9050 + k, w("99"));
    }
    let r = m.go(10);
    halted_at(&r, 5);
    assert_eq!(ias(&m, 9050), w("-3"));
    assert_eq!(ias(&m, 9051), w("1000000001"));
    assert_eq!(ias(&m, 9052), Word::ZERO);
    assert_eq!(ias(&m, 9059), Word::MINUS_ZERO);
    assert_eq!(m.tape_indicator(), TapeIndicator::Off);
    assert_eq!(m.ias_ring(), 0);
}

#[test]
fn rtn_record_length_must_fit_the_ias_from_the_ring() {
    // SET 9040 then RTN: 20 words = 200 characters expected.
    let prog = [
        (0u16, ins(27, 9040, 1)),
        (1, ins(4, 8010, 2)),
        (2, ins(1, 0, 0)),
    ];
    for (chars, indicator) in [
        (190, TapeIndicator::ShortRecord),
        (210, TapeIndicator::LongRecord),
        (200, TapeIndicator::Off),
    ] {
        let mut m = machine(true, &prog);
        m.attach_tape(0, reel(&[data(&numeric_record(chars / 10, 1))]), false);
        let r = m.go(10);
        halted_at(&r, 2);
        assert_eq!(m.tape_indicator(), indicator, "{chars} characters");
        let first = ias(&m, 9040);
        if indicator == TapeIndicator::Off {
            assert_eq!(first, w("1"));
            assert_eq!(ias(&m, 9059), w("20"));
            assert_eq!(m.ias_ring(), 0);
        } else {
            assert_eq!(first, Word::ZERO, "nothing transferred");
            assert_eq!(m.ias_ring(), 40, "the ring did not move");
        }
    }
}

#[test]
fn bad_characters_stop_the_transfer_with_the_indicator() {
    let prog = [
        (0u16, ins(27, 9058, 1)),
        (1, ins(4, 8010, 2)),
        (2, ins(1, 0, 0)),
    ];
    // word 1 fine, word 2 without its sign over-punch
    for bad in ["0000000001", "00000000x?", "000000000a"] {
        let mut m = machine(true, &prog);
        let rec = format!("000000000A{bad}");
        m.attach_tape(0, reel(&[data(&rec)]), false);
        halted_at(&m.go(10), 2);
        assert_eq!(m.tape_indicator(), TapeIndicator::BadCharacter, "{bad}");
        assert_eq!(ias(&m, 9058), w("1"), "the words before it are stored");
        assert_eq!(m.ias_ring(), 59);
    }
}

#[test]
fn wta_rta_alphameric_blocks() {
    // One IAS block 9050–9059: control word 9059 = 0000000088 → words 9050, 9051 alphabetic.
    let prog = [
        (0u16, ins(27, 9050, 1)),
        (1, ins(7, 8011, 2)),
        (2, ins(55, 8011, 3)),
        (3, ins(27, 9050, 4)),
        (4, ins(5, 8011, 5)),
        (5, ins(1, 0, 0)),
    ];
    let mut m = machine(true, &prog);
    m.attach_tape(1, TapeImage::new(), false);
    m.write(9050, w("6162636465")); // ABCDE
    m.write(9051, w("-8889900000")); // YZ0, sign dropped
    m.write(9052, w("-12"));
    m.write(9059, w("88"));
    let r = m.go(3);
    assert_eq!(r.instructions, 3);
    let rec = m.tape(1).unwrap().records();
    let mut expect = String::from("000000008H"); // control word +88
    expect.push_str("ABCDE");
    expect.push_str("YZ0  ");
    expect.push_str("000000001K"); // −12
    for _ in 3..9 {
        expect.push_str("000000000?");
    }
    assert_eq!(rec, vec![data(&expect)]);
    for a in 9050..9060 {
        m.write(a, Word::ZERO);
    }
    halted_at(&m.go(10), 5);
    assert_eq!(m.tape_indicator(), TapeIndicator::Off);
    assert_eq!(ias(&m, 9050), w("6162636465"));
    assert_eq!(ias(&m, 9051), w("8889900000"));
    assert_eq!(ias(&m, 9052), w("-12"));
    assert_eq!(ias(&m, 9059), w("88"));
    // A record too short or too long for one block sets the indicator.
    for (len, ind) in [
        (54, TapeIndicator::ShortRecord),
        (101, TapeIndicator::LongRecord),
    ] {
        let mut m = machine(
            true,
            &[
                (0, ins(27, 9050, 1)),
                (1, ins(5, 8010, 2)),
                (2, ins(1, 0, 0)),
            ],
        );
        m.attach_tape(0, reel(&[data(&"0".repeat(len))]), false);
        halted_at(&m.go(10), 2);
        assert_eq!(m.tape_indicator(), ind, "{len}");
    }
}

#[test]
fn rtc_reads_without_transfer_and_marks_give_end_of_file() {
    // RTC 8010; NTS → 0003 (taken: no indicator); 0003 RTC (the mark); NEF 0005 (not taken,
    // EOF) → 0006 HLT 0006; 0005 HLT 0005.
    let prog = [
        (0u16, ins(3, 8010, 1)),
        (1, ins(25, 3, 2)),
        (2, ins(1, 2, 2)),
        (3, ins(3, 8010, 4)),
        (4, ins(54, 5, 6)),
        (5, ins(1, 5, 5)),
        (6, ins(1, 6, 6)),
    ];
    let mut m = machine(true, &prog);
    m.attach_tape(
        0,
        reel(&[data(&numeric_record(10, 1)), TapeRecord::Mark]),
        false,
    );
    let r = m.go(100);
    assert_eq!(
        (r.stop.kind, r.stop.ar),
        (StopKind::Programmed, 6),
        "{}",
        r.stop
    );
    assert_eq!(m.tape_indicator(), TapeIndicator::EndOfFile);
    assert_eq!(ias(&m, 9050), Word::ZERO, "RTC transfers nothing");
    // Reading on: the end of the recorded tape.
    m.set_ar(0);
    m.go(1);
    assert_eq!(m.tape_indicator(), TapeIndicator::EndOfTape);
}

#[test]
fn wtm_bst_and_the_load_point() {
    // WTN (ring 50); WTM; BST (over the mark); BST (over the record); BST at the load point;
    // RTN reads the record again.
    let prog = [
        (0u16, ins(27, 9050, 1)),
        (1, ins(6, 8013, 2)),
        (2, ins(56, 8013, 3)),
        (3, ins(57, 8013, 4)),
        (4, ins(57, 8013, 5)),
        (5, ins(57, 8013, 6)),
        (6, ins(27, 9050, 7)),
        (7, ins(4, 8013, 8)),
        (8, ins(1, 0, 0)),
    ];
    let mut m = machine(true, &prog);
    m.attach_tape(3, TapeImage::new(), false);
    m.write(9055, w("55"));
    halted_at(&m.go(100), 8);
    assert_eq!(m.tape_indicator(), TapeIndicator::Off);
    assert_eq!(ias(&m, 9055), w("55"));
    let recs = m.tape(3).unwrap().records();
    assert_eq!(recs.len(), 2);
    assert_eq!(recs[1], TapeRecord::Mark);
}

#[test]
fn write_protect_no_reel_and_no_control_unit() {
    let prog = [
        (0u16, ins(27, 9050, 1)),
        (1, ins(6, 8010, 2)),
        (2, ins(25, 4, 3)),
        (3, ins(1, 3, 3)),
        (4, ins(1, 4, 4)),
    ];
    let mut m = machine(true, &prog);
    let before = reel(&[data("0000000000")]);
    m.attach_tape(0, before.clone(), true);
    let r = m.go(100);
    assert_eq!(r.stop.ar, 3, "NTS not taken: {}", r.stop);
    assert_eq!(m.tape_indicator(), TapeIndicator::WriteProtected);
    assert_eq!(m.tape(0).unwrap().as_bytes(), before.as_bytes());
    assert_eq!(
        m.ias_ring(),
        0,
        "the words were taken from the IAS all the same"
    );
    // No reel: the indicator, no stop.
    let mut m = machine(true, &prog);
    let r = m.go(100);
    assert_eq!(r.stop.ar, 3);
    assert_eq!(m.tape_indicator(), TapeIndicator::NoReel);
    // Without the 652 the tape ops are unknown and 8010 is no address.
    let mut m = Machine::new(Config {
        storage_unit: true,
        ..Config::default()
    });
    m.write(0, ins(4, 8010, 1));
    m.set_ar(0);
    assert_eq!(m.go(5).stop.kind, StopKind::UnknownOpcode);
    m.write(0, ins(0, 8010, 1));
    assert_eq!(m.go(5).stop.kind, StopKind::AddressError);
}

#[test]
fn a_record_longer_than_the_buffer_stops_with_io_error() {
    let mut m = machine(true, &[(0, ins(3, 8014, 1)), (1, ins(1, 0, 0))]);
    m.attach_tape(4, reel(&[data(&"0".repeat(1026))]), false);
    let r = m.go(5);
    assert_eq!((r.stop.kind, r.stop.ar), (StopKind::IoError, 8014));
}

#[test]
fn a_write_with_an_invalid_ias_word_stops_before_the_tape_moves() {
    let mut m = machine(
        true,
        &[
            (0, ins(27, 9050, 1)),
            (1, ins(6, 8010, 2)),
            (2, ins(1, 0, 0)),
        ],
    );
    m.attach_tape(0, TapeImage::new(), false);
    m.inject_fault(9053, 4, 0).unwrap();
    let r = m.go(5);
    assert_eq!(
        r.stop.kind,
        StopKind::Validity {
            address: 9053,
            position: 4
        }
    );
    assert!(m.tape(0).unwrap().as_bytes().is_empty());
    assert_eq!(m.ias_ring(), 50);
}

#[test]
fn end_of_tape_after_2400_feet() {
    // A record of 10 characters uses (10 × 0.005 + 0.75) × 1000 = 800 thousandths of an inch;
    // the reel's 28 800 inches are used up after 36 000 records: the 36 001st write sets the
    // end-of-tape indicator (and is written).
    let prog = [(0u16, ins(27, 9059, 1)), (1, ins(6, 8010, 0))];
    let mut m = machine(false, &prog);
    m.attach_tape(0, TapeImage::new(), false);
    m.go(2 * 36_000);
    assert_eq!(m.tape_indicator(), TapeIndicator::Off);
    m.go(2);
    assert_eq!(m.tape_indicator(), TapeIndicator::EndOfTape);
    assert_eq!(m.tape(0).unwrap().as_bytes().len(), 36_001 * 18);
}

// ---------------------------------------------------------------- tape: interlocks and timing

#[test]
fn a_second_tape_op_waits_for_the_unit() {
    // Ring 50: a record of 10 words, 100 characters; the first RTN leaves the ring at 0, so the
    // second expects 600 characters and meets a short record (nothing transferred).
    // 0000 RTN 8010 → 0001 RTN 8010 → 0002 HLT. GO: iteration 1 has p = 1. RTN at 0000
    // executes at t = 50 (p = 0); S = 5, ready 56. Completion: 11 + 100 × 0.068 / 0.096 = 81.8
    // → 81 word times, at the start of t = 50 + 81 + 1 = 132. RTN at 0001 is fetched at t = 101
    // (p = 1) and waits for the unit until 132; S = 5 → 138; HLT at 0002 at the first p = 2 from
    // 138: t = 152.
    let prog = [
        (0u16, ins(4, 8010, 1)),
        (1, ins(4, 8010, 2)),
        (2, ins(1, 0, 0)),
    ];
    let records = [data(&numeric_record(10, 1)), data(&numeric_record(10, 11))];
    for (timing, word_times) in [(true, 152), (false, 3)] {
        let (m, r) = run_with_tape(timing, &prog, &records, 50);
        halted_at(&r, 2);
        // Without timing (SIMH FAST) every instruction is one word time.
        assert_eq!(r.word_times, word_times, "timing {timing}");
        assert_eq!(ias(&m, 9050), w("1"));
        assert_eq!(ias(&m, 9059), w("10"));
        assert_eq!(m.tape_indicator(), TapeIndicator::ShortRecord);
    }
}

#[test]
fn nts_waits_for_the_tape_control_and_ias_access_for_the_ias() {
    // Ring 59 (a 10-character record, completion 11 + 7.08 → 18 word times).
    // 0000 RTN 8010 at t = 50; completion at the start of 50 + 18 + 1 = 69.
    // 0001 NTS 0002: fetched at t = 51 (p = 1, ready 56 → t = 101): already free. To see the
    // wait, NTS is put at 0006: fetched at t = 56 (p = 6), waits until 69, S = 3 (taken) → 73;
    // HLT at 0023 (p = 23) from 73: t = 73 (p = 23).
    let prog = [
        (0u16, ins(4, 8010, 6)),
        (6, ins(25, 23, 5)),
        (23, ins(1, 0, 0)),
    ];
    let (_, r) = run_with_tape(true, &prog, &[data("000000004D")], 59);
    halted_at(&r, 23);
    assert_eq!(r.word_times, 73);
    // An operand read from the IAS waits the same way: RAU 9059 at 0006 (R op, no drum wait)
    // executes at 69, S = 5 (p 19 odd: no +1 for RAU, which adds 1 when even) → ready 75;
    // HLT at 0025 (p = 25) at t = 75.
    let prog = [
        (0u16, ins(4, 8010, 6)),
        (6, ins(60, 9059, 25)),
        (25, ins(1, 0, 0)),
    ];
    let (m, r) = run_with_tape(true, &prog, &[data("000000004D")], 59);
    halted_at(&r, 25);
    assert_eq!(r.word_times, 75);
    assert_eq!(m.upper(), w("44"));
}

#[test]
fn rewind_frees_the_control_after_35_ms_and_the_unit_after_one_second() {
    // 0000 RTC 8010 (a record of 10 characters: 11 + 7.08 → 18 word times, done at the start of
    // 50 + 18 + 1 = 69), S = 5 → 56; 0006 RWD 8010 waits for the unit until 69, S = 5; the
    // control is free at 69 + 364 + 1 = 434, the unit 10416 word times (1 s) later: 10850.
    // 0011 NTS 0037 waits for the control until 434, taken: S = 3 → 438; HLT at 0037 from 438
    // (p = 38): t = 487.
    let prog = [
        (0u16, ins(3, 8010, 6)),
        (6, ins(55, 8010, 11)),
        (11, ins(25, 37, 12)),
        (37, ins(1, 0, 38)),
        (38, ins(3, 8010, 39)),
        (39, ins(1, 0, 0)),
    ];
    let mut m = machine(true, &prog);
    m.attach_tape(0, reel(&[data("000000004D")]), false);
    let r = m.go(10);
    halted_at(&r, 37);
    assert_eq!(r.word_times, 487);
    // GO again (at the IA 0038): a new GO clears the interlocks but not the unit, busy until
    // 10850 (counted from the machine's start); RTC at 0038 waits for it, S = 5 → 10856; HLT
    // at 0039: this GO started at 487, so p(10856) = 10369 mod 50 = 19 → t = 10876, 10389 word
    // times in this GO.
    let r = m.go(10);
    halted_at(&r, 39);
    assert_eq!(r.word_times, 10389);
}

/// `prog` with `records` on tape unit 0 and the IAS ring at `ring`, run from 0000 (at most 10
/// instructions).
fn run_with_tape(
    timing: bool,
    prog: &[(u16, Word)],
    records: &[TapeRecord],
    ring: u16,
) -> (Machine, RunReport) {
    let mut m = machine(timing, prog);
    m.attach_tape(0, reel(records), false);
    set_ring(&mut m, ring);
    m.set_ar(0);
    let r = m.go(10);
    (m, r)
}

/// Move the IAS ring to `ring` with a SET run in its own GO (at 1999).
fn set_ring(m: &mut Machine, ring: u16) {
    let save = m.read(1999).unwrap();
    m.write(1999, ins(27, 9000 + ring, 1998));
    let save2 = m.read(1998).unwrap();
    m.write(1998, ins(1, 0, 0));
    m.set_ar(1999);
    m.go(2);
    m.write(1999, save);
    m.write(1998, save2);
    assert_eq!(m.ias_ring(), ring as u8);
}

#[test]
fn tape_ops_are_the_table_s_tape_family() {
    // The op table maps every tape op to its family (a guard for the dispatch above).
    for (op, t) in [
        (3u8, TapeOp::ReadCheck),
        (4, TapeOp::ReadNumeric),
        (5, TapeOp::ReadAlpha),
        (6, TapeOp::WriteNumeric),
        (7, TapeOp::WriteAlpha),
        (55, TapeOp::Rewind),
        (56, TapeOp::WriteMark),
        (57, TapeOp::Backspace),
    ] {
        assert_eq!(isa::op(op).unwrap().family, isa::Family::Tape(t));
    }
}

// ---------------------------------------------------------------- RAMAC

/// A RAMAC program: LDD the address word at 0100 into the distributor, then the op.
fn ramac_machine(timing: bool, prog: &[(u16, Word)], address: &str) -> Machine {
    let mut m = machine(timing, prog);
    m.write(100, w(address));
    m
}

#[test]
fn wds_then_rds_round_trip_and_the_blank_file() {
    // 0000 LDD 0100 (address 0 12 34 0: unit 0, disk 12, track 34, arm 0); 0001 WDS 9000;
    // 0002 SDS 9000 (waits for the arm: the write is done); 0003 HLT | 0004 RDS 9000; 0005 SDS;
    // 0006 HLT.
    let prog = [
        (0u16, ins(69, 100, 1)),
        (1, ins(87, 9000, 2)),
        (2, ins(85, 9000, 3)),
        (3, ins(1, 0, 4)),
        (4, ins(86, 9000, 5)),
        (5, ins(85, 9000, 6)),
        (6, ins(1, 0, 0)),
    ];
    let mut m = ramac_machine(true, &prog, "0000012340");
    m.attach_disk(0, DiskImage::new());
    for k in 0..60 {
        m.write(9000 + k, Word::from_i64(k as i64 - 30).unwrap());
    }
    m.write(9030, Word::MINUS_ZERO);
    set_ring(&mut m, 17);
    m.set_ar(0);
    halted_at(&m.go(10), 3);
    let d = m.disk(0).unwrap();
    assert_eq!(d.as_bytes().len(), 7_200_000, "filled at the first command");
    // disk 12, track 34: byte 12 × 72000 + 34 × 720; ten digits, the sign, the filler kept
    let at = 12 * 72_000 + 34 * 720;
    assert_eq!(&d.as_bytes()[at..at + 12], b"0000000030- ");
    assert_eq!(&d.as_bytes()[at + 360..at + 372], b"0000000000- ");
    assert_eq!(&d.as_bytes()[at + 59 * 12..at + 60 * 12], b"0000000029+\r");
    // the rest is blank, a carriage return after every sixth word
    assert_eq!(&d.as_bytes()[..12], b"            ");
    assert_eq!(d.as_bytes()[71], b'\r');
    assert_eq!(m.ias_ring(), 0, "WDS sets the ring to 0");
    for k in 0..60 {
        m.write(9000 + k, w("7"));
    }
    set_ring(&mut m, 5);
    m.set_ar(4);
    halted_at(&m.go(10), 6);
    assert_eq!(ias(&m, 9000), w("-30"));
    assert_eq!(ias(&m, 9030), Word::MINUS_ZERO);
    assert_eq!(ias(&m, 9059), w("29"));
    assert_eq!(m.ias_ring(), 0, "RDS sets the ring to 0");
    // A blank track reads as +0.
    let prog = [
        (0u16, ins(69, 100, 1)),
        (1, ins(86, 9000, 2)),
        (2, ins(85, 9000, 3)),
        (3, ins(1, 0, 0)),
    ];
    let mut m = ramac_machine(true, &prog, "0000000010");
    m.attach_disk(0, DiskImage::new());
    m.write(9007, w("7"));
    halted_at(&m.go(10), 3);
    assert_eq!(ias(&m, 9007), Word::ZERO);
}

#[test]
fn the_unit_and_arm_check_and_a_unit_without_a_file() {
    let prog = [
        (0u16, ins(69, 100, 1)),
        (1, ins(85, 9000, 2)),
        (2, ins(1, 0, 0)),
    ];
    for (address, ok) in [
        ("0000000003", false), // arm 3
        ("0000400000", false), // unit 4
        ("0000300002", true),  // unit 3, arm 2
        ("9900300002", true),  // digits above the sixth are not part of the address
    ] {
        let mut m = ramac_machine(true, &prog, address);
        m.attach_disk(3, DiskImage::new());
        let r = m.go(10);
        if ok {
            halted_at(&r, 2);
        } else {
            assert_eq!(
                (r.stop.kind, r.stop.ar),
                (StopKind::IoError, 9000),
                "{address}"
            );
        }
    }
    // Unit 1 has no file.
    let mut m = ramac_machine(true, &prog, "0000100000");
    m.attach_disk(0, DiskImage::new());
    assert_eq!(m.go(10).stop.kind, StopKind::IoError);
    // The same run gives the same result every time (the reference's check does not).
    let runs: Vec<_> = (0..20)
        .map(|_| {
            let mut m = ramac_machine(true, &prog, "0000000002");
            m.attach_disk(0, DiskImage::new());
            let r = m.go(10);
            (r, m.disk(0).unwrap().as_bytes().len())
        })
        .collect();
    assert!(runs.iter().all(|x| *x == runs[0]));
    // Without the 653 the RAMAC ops' 9000 is no address.
    let mut m = Machine::new(Config {
        control_unit: true,
        ..Config::default()
    });
    m.write(0, ins(85, 9000, 1));
    m.set_ar(0);
    assert_eq!(m.go(5).stop.kind, StopKind::AddressError);
}

#[test]
fn seek_and_read_timing() {
    // 0000 LDD 0100 at t = 50 (operand 0100 at p = 0 too), S = 4 → ready 55.
    // 0005 SDS 9000 (unit 0, disk 00, track 10, arm 1) at t = 55: motion 50 + 2 × 10 + 25 = 95
    // ms. The unit checks its arms every 104 word times from the command: at the start of
    // 55 + 105 = 160, 264, …; the n-th check sees ⌊104 n × 0.096⌋ ms = 9, 19, …, 89, 99: done at
    // the 10th, t = 56 + 1040 = 1096. S = 5 → 61. 0011 RDS 9000 (the same address) waits for
    // its arm (1096; the control's 781 word times end at 836). The arm is on the track: 110 ms,
    // done at the 12th check (⌊1248 × 0.096⌋ = 119; the 11th sees 109): 1097 + 1248 = 2345.
    // S = 5 → 1102. 0001 RAU 9003 (an IAS operand) waits for the IAS until 2345 (p = 45, odd:
    // S = 5) → 2351; HLT at 0049: t = 2399.
    let prog = [
        (0u16, ins(69, 100, 5)),
        (5, ins(85, 9000, 11)),
        (11, ins(86, 9000, 1)),
        (1, ins(60, 9003, 49)),
        (49, ins(1, 0, 0)),
    ];
    for (timing, word_times) in [(true, 2399), (false, 5)] {
        // Without timing every op is one word time, and a command is done before the next op.
        let mut m = ramac_machine(timing, &prog, "0000000101");
        m.attach_disk(0, DiskImage::new());
        m.write(9003, w("5"));
        let r = m.go(10);
        halted_at(&r, 49);
        assert_eq!(r.word_times, word_times, "timing {timing}");
        assert_eq!(m.upper(), Word::ZERO, "the blank track read into the IAS");
    }
}

#[test]
fn one_disk_arm_folds_every_arm_onto_arm_0() {
    // SDS arm 1 then SDS arm 2: with 1DSKARM the second waits for the first (same arm 0).
    let prog = [
        (0u16, ins(69, 100, 5)),
        (5, ins(85, 9000, 11)),
        (11, ins(69, 101, 17)),
        (17, ins(85, 9000, 23)),
        (23, ins(1, 0, 0)),
    ];
    let times: Vec<u64> = [false, true]
        .iter()
        .map(|&one_arm| {
            let mut m = Machine::new(Config {
                one_disk_arm: one_arm,
                ..config(true)
            });
            for &(a, x) in &prog {
                m.write(a, x);
            }
            m.write(100, w("0000000001"));
            m.write(101, w("0000000002"));
            m.attach_disk(0, DiskImage::new());
            m.set_ar(0);
            let r = m.go(10);
            halted_at(&r, 23);
            r.word_times
        })
        .collect();
    // The first SDS executes at 55 (as in seek_and_read_timing), S = 5 → 61; LDD 0101 at 0011
    // reads 0101 at p = 1, t = 101, S = 4 → 106; SDS at 0017 (fetched at 117). Two arms: it
    // waits only for the control's 781 word times: 836; S = 5 → 842; HLT at 0023 → 873. One
    // arm: it waits for the first seek (arm 0 from track 0 to track 0: 50 + 25 = 75 ms, done at
    // the 8th check, ⌊832 × 0.096⌋ = 79: 56 + 832 = 888); S = 5 → 894; HLT → 923.
    assert_eq!(times, vec![873, 923]);
}

#[test]
fn a_write_of_an_invalid_ias_word_is_a_validity_stop() {
    let prog = [
        (0u16, ins(69, 100, 1)),
        (1, ins(87, 9000, 2)),
        (2, ins(1, 0, 0)),
    ];
    let mut m = ramac_machine(true, &prog, "0000000000");
    m.attach_disk(0, DiskImage::new());
    m.inject_fault(9044, 2, 0).unwrap();
    let r = m.go(10);
    assert_eq!(
        r.stop.kind,
        StopKind::Validity {
            address: 9044,
            position: 2
        }
    );
    assert!(m.disk(0).unwrap().is_empty(), "nothing written");
}

#[test]
fn sds_does_not_move_the_ring_and_a_detach_drops_the_command() {
    let prog = [
        (0u16, ins(69, 100, 1)),
        (1, ins(87, 9000, 2)),
        (2, ins(1, 0, 0)),
    ];
    let mut m = ramac_machine(true, &prog, "0000000000");
    m.attach_disk(0, DiskImage::new());
    set_ring(&mut m, 33);
    m.write(1, ins(85, 9000, 2));
    m.set_ar(0);
    halted_at(&m.go(10), 2);
    assert_eq!(m.ias_ring(), 33);
    // A WDS whose completion is still pending when the machine stops, then a re-attach: the
    // write is lost, as in the reference (its detach cancels the pending command).
    m.write(1, ins(87, 9000, 2));
    m.set_ar(0);
    halted_at(&m.go(10), 2);
    let pack = m.detach_disk(0).unwrap();
    assert_eq!(
        &pack.as_bytes()[..11],
        b"           ",
        "the write had not completed"
    );
}
