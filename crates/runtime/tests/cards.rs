//! READ / PUNCH / PRINT through compiled MAC programs: data cards in, punched cards out.

use cards::Card;
use mac::runtime::Routine;
use runtime::{data_cards, routines_used, run_program, Limits};

fn compile(src: &str) -> Vec<Card> {
    let c = mac::compile(src, "t.mac").unwrap_or_else(|d| panic!("{d:#?}"));
    let asm = soap::assemble(&c.soap, &soap::Options::default());
    assert!(!asm.has_errors(), "{:#?}", asm.diagnostics);
    asm.deck.iter().map(|l| Card::from_text(l)).collect()
}

#[test]
fn read_punch_round_trip() {
    let prog = compile(
        "      READ A, B, C\n      PUNCH C, B, A, A+B\n      READ D\n      PUNCH D\n      STOP\n",
    );
    let used = routines_used(&prog);
    assert!(used.contains(&Routine::RdVal) && used.contains(&Routine::PcVal));
    let data = data_cards(&[
        1.5,
        -2.25e-7,
        123456.78,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        -9.8765432e30,
    ])
    .unwrap();
    let out = run_program(
        &prog,
        &data,
        &Limits {
            instructions: 1_000_000,
            timing: true,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(out.stopped_normally(), "{:?}", out.stop);
    assert_eq!(out.values.len(), 2);
    let sum = runtime::decode_float_word(runtime::encode_float_word(1.5 - 2.25e-7));
    assert_eq!(&out.values[0][..4], &[123456.78, -2.25e-7, 1.5, sum]);
    assert!(out.values[0][4..].iter().all(|&v| v == 0.0));
    assert_eq!(out.values[1][0], -9.8765432e30);
    println!(
        "word times {} instructions {}",
        out.word_times, out.instructions
    );
}

#[test]
fn long_lists_continue_on_new_cards_and_print_tags_every_card() {
    let prog = compile("      INTEGER I\n      ARRAY V(10)\n      I = 1\n 1    V$I = FLOAT(I)\n      I = I + 1\n      IF I <= 10 GO TO 1\n      PUNCH V$1, V$2, V$3, V$4, V$5, V$6, V$7, V$8, V$9, V$10\n      PRINT V$1, V$2, V$3, V$4, V$5, V$6, V$7, V$8, V$9\n      STOP\n");
    let out = run_program(&prog, &[], &Limits::default());
    let out = match out {
        Ok(o) => o,
        Err(e) => panic!("{e}"),
    };
    assert!(out.stopped_normally(), "{:?}", out.stop);
    assert_eq!(out.values.len(), 4, "{:?}", out.values);
    assert_eq!(out.values[0], (1..=8).map(|v| v as f64).collect::<Vec<_>>());
    assert_eq!(&out.values[1][..2], &[9.0, 10.0]);
    // PRINT: word 1 = the tag (plain integer word), 7 values per card
    let tag1 = cards::read_card(cards::Wiring::EightWord, &out.punched[2]).words[0];
    let tag2 = cards::read_card(cards::Wiring::EightWord, &out.punched[3]).words[0];
    assert_eq!(tag1, tag2);
    assert!(tag1.to_i64().unwrap() > 0);
    assert_eq!(&out.values[2][1..], &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]);
    assert_eq!(&out.values[3][1..3], &[8.0, 9.0]);
}

#[test]
fn a_domain_error_ends_the_run_with_the_routine_code() {
    let prog =
        compile("      X = 0.\n      X = X - 1.\n      Y = SQRT(X)\n      PUNCH Y\n      STOP\n");
    let out = run_program(&prog, &[], &Limits::default()).unwrap();
    assert_eq!(out.domain_error(), Some(Routine::Sqrt), "{:?}", out.stop);
    assert!(out.punched.is_empty());
}

/// The cards a run streams to its sink are the cards it keeps, with the same word counts, the
/// same stop and counts; a card limit gives exactly the first N cards; a sink that says
/// `Break` ends the run in the piece of that card.
#[test]
fn a_streamed_run_gives_the_cards_a_kept_run_keeps() {
    let forever = compile(
        "      INTEGER I\n      I = 0\n    5 I = I + 1\n      PUNCH FLOAT(I)\n      PRINT FLOAT(I), 2.\n      GO TO 5\n      STOP\n",
    );
    let limits = Limits {
        cards: 25_000,
        ..Limits::default()
    };
    let prepared = || runtime::prepare_program(&forever, &[], &limits).unwrap();
    let kept = prepared().run(&limits, machine::NoObserver);
    let mut streamed = Vec::new();
    let out = prepared().run_streamed(&limits, machine::NoObserver, |card, words| {
        streamed.push((*card, words));
        std::ops::ControlFlow::Continue(())
    });
    assert!(kept.card_limit && out.card_limit);
    assert_eq!(streamed.len(), 25_000);
    assert_eq!(kept.punched.len(), 25_000);
    assert!(out.punched.is_empty() && out.values.is_empty() && out.words.is_empty());
    for (k, (card, words)) in streamed.iter().enumerate() {
        assert_eq!(*card, kept.punched[k], "card {k}");
        assert_eq!(*words, Some(kept.words[k]), "card {k}");
        assert_eq!(runtime::decode_card(card), kept.values[k]);
    }
    assert_eq!(
        (kept.words[0].count, kept.words[0].print),
        (1, false),
        "PUNCH FLOAT(I)"
    );
    assert!(kept.words[1].print, "PRINT");
    assert_eq!((out.stop, out.instructions), (kept.stop, kept.instructions));
    // no card at all allowed: the first one ends the run
    let none = Limits { cards: 0, ..limits };
    let mut given = 0;
    let out = runtime::prepare_program(&forever, &[], &none)
        .unwrap()
        .run_streamed(&none, machine::NoObserver, |_, _| {
            given += 1;
            std::ops::ControlFlow::Continue(())
        });
    assert!(out.card_limit && given == 0);
    // the sink ends the run: no more cards after its Break
    let mut given = 0;
    let out = prepared().run_streamed(&limits, machine::NoObserver, |_, _| {
        given += 1;
        match given {
            3 => std::ops::ControlFlow::Break(()),
            _ => std::ops::ControlFlow::Continue(()),
        }
    });
    assert_eq!(given, 3);
    assert!(!out.card_limit && !out.timed_out);
    assert!(out.instructions < kept.instructions);
}
