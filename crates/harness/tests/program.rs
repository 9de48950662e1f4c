//! The trajectory program compiles (crates/mac) and assembles (crates/soap); the committed data
//! deck is the one the harness builds. Set HARNESS_UPDATE=1 to rewrite programs/table_v.dck.

use std::path::PathBuf;

fn repo(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

#[test]
fn trajectory_mac_compiles_and_assembles() {
    let b = harness::emulator::build().unwrap_or_else(|e| panic!("{e}"));
    assert!(b.compiled.symbols <= 400, "SOAP II holds 400 symbols");
    assert!(b.load_deck.lines().count() > 100);
    // the program uses the three-line notation and INTEGRATE
    let src = harness::engine::TRAJECTORY_MAC;
    assert!(src.lines().any(|l| l.starts_with('E')));
    assert!(src.contains("INTEGRATE T STEP H: X, Y, VX, VY"));
    assert!(src.lines().all(|l| l.chars().count() <= 80));
}

#[test]
fn table_v_deck_is_current() {
    let want = harness::emulator::table_v_deck_text().unwrap();
    let path = repo("programs/table_v.dck");
    if std::env::var_os("HARNESS_UPDATE").is_some() {
        std::fs::write(&path, &want).unwrap();
    }
    let have = std::fs::read_to_string(&path).unwrap();
    assert_eq!(
        have, want,
        "programs/table_v.dck is stale (HARNESS_UPDATE=1 rewrites it)"
    );
    assert_eq!(
        have,
        harness::engine::TABLE_V_DCK,
        "rebuild: the embedded copy is stale"
    );
    // four trajectories and the blank stop card; Um in 4-digit radians
    let cards: Vec<&str> = have.lines().collect();
    assert_eq!(cards.len(), 5);
    assert!(
        cards[0].starts_with("300000005110000000513491000050127000004634910000490000000000"),
        "{}",
        cards[0]
    );
}

#[test]
fn table_v_deck_decodes_to_the_cases() {
    let deck = cards::Deck::parse(harness::engine::TABLE_V_DCK.as_bytes()).unwrap();
    let v: Vec<[f64; 8]> = deck
        .cards
        .iter()
        .map(|c| harness::deck::values_of(c).unwrap())
        .collect();
    let um = [0.3491, 0.4538, 0.3142, 0.2094];
    for (k, case) in reference::Case::ALL.iter().enumerate() {
        let (ni, tv, _) = case.inputs();
        assert_eq!(
            &v[k][..7],
            &[ni, tv, um[k], 1.27e-5, 0.03491, 0.0, 0.85],
            "case {case}"
        );
    }
    assert_eq!(v[4], [0.0; 8]);
}

/// The numbers written in `programs/trajectory.mac` (comment lines and the exponent lines of
/// the three-line notation aside), rounded to 8 digits as the compiler holds them.
fn program_literals() -> Vec<f64> {
    let mut out = Vec::new();
    for line in harness::engine::TRAJECTORY_MAC.lines() {
        if line.starts_with('C') || line.starts_with('E') {
            continue;
        }
        let body = line.get(5..).unwrap_or("");
        let bytes: Vec<char> = body.chars().collect();
        let mut i = 0;
        while i < bytes.len() {
            let c = bytes[i];
            let starts = c.is_ascii_digit()
                || (c == '.' && bytes.get(i + 1).is_some_and(|d| d.is_ascii_digit()));
            let in_name = i > 0 && bytes[i - 1].is_ascii_alphanumeric();
            if starts && !in_name {
                let mut j = i;
                while j < bytes.len()
                    && (bytes[j].is_ascii_digit()
                        || bytes[j] == '.'
                        || (bytes[j] == 'E'
                            && bytes
                                .get(j + 1)
                                .is_some_and(|d| *d == '-' || d.is_ascii_digit()))
                        || (bytes[j] == '-' && j > 0 && bytes[j - 1] == 'E'))
                {
                    j += 1;
                }
                let text: String = bytes[i..j].iter().collect();
                let v: f64 = text.replace('E', "e").parse().unwrap();
                out.push(reference::decimal::round8(v));
                if bytes.get(i.wrapping_sub(1)) == Some(&'-')
                    || (i >= 2 && bytes[i - 2] == '(' && bytes[i - 1] == '-')
                {
                    out.push(-reference::decimal::round8(v));
                }
                i = j;
            } else {
                i += 1;
            }
        }
    }
    out
}

#[test]
fn program_constants_are_the_model_constants() {
    // The model is written once (crates/reference); the 650 program holds its constants as
    // literals. Every constant of the model must be one of them, to 8 digits.
    use reference::aerodynamics::{CD0_KNOTS, TABLE_I, TABLE_II};
    use reference::atmosphere::{DENSITY_SEGMENTS, SOUND_SEGMENTS};
    let lits = program_literals();
    let p = reference::Case::A.params();
    let r8 = reference::decimal::round8;
    let mut want: Vec<(String, f64)> = Vec::new();
    let mut add = |name: &str, v: f64| want.push((name.to_string(), r8(v)));
    for (k, &(from, coef, scale)) in DENSITY_SEGMENTS.iter().enumerate() {
        if k > 0 {
            add("density break", from);
            add("density coefficient", coef);
        }
        add("density scale", scale);
    }
    for (k, &(from, a, b)) in SOUND_SEGMENTS.iter().enumerate() {
        if k > 0 {
            add("sound break", from);
        }
        add("sound a", a);
        if b != 0.0 {
            add("sound b", b.abs());
        }
    }
    for l in TABLE_I.iter().chain(&TABLE_II) {
        if l.from > 0.0 {
            add("table break", l.from);
        }
        add("table a", l.a);
        if l.b != 0.0 {
            add("table b", l.b);
        }
    }
    for w in CD0_KNOTS.windows(2) {
        let ((m0, c0), (m1, c1)) = (w[0], w[1]);
        add("C_D0 knot M", m0);
        add("C_D0 knot", c0);
        add("C_D0 slope", (c1 - c0) / (m1 - m0));
    }
    add("last C_D0 knot M", CD0_KNOTS[3].0);
    add("last C_D0 knot", CD0_KNOTS[3].1);
    add("I_s", p.is);
    add("burnout fraction", p.burnout_fraction);
    add("c = I_s g0", p.c());
    add("g0", p.g0);
    add("g_ave", p.g_ave);
    add("S/A", p.s_over_a);
    add("deg per rad", p.deg_per_rad);
    add("pi/2", std::f64::consts::FRAC_PI_2);
    add("h vertical long", p.h_vertical_long);
    add("h fine", p.h_fine);
    let missing: Vec<&(String, f64)> = want.iter().filter(|(_, v)| !lits.contains(v)).collect();
    assert!(
        missing.is_empty(),
        "constants of the model missing from trajectory.mac: {missing:?}"
    );
}

#[cfg(feature = "emulator")]
#[test]
fn the_fast_cycle_and_the_general_step_run_the_same_trajectories() {
    // An inspector (tracing nothing) makes every instruction take the general step; without it
    // almost every one takes the fast cycle (index tags, IAS data addresses and all): the
    // punched cards, instruction counts and word times must be the same, case by case.
    use harness::emulator::{run, run_inspected};
    use reference::{Case, Model};
    for case in Case::ALL {
        let inputs = [harness::Inputs::of_case(case)];
        let fast = run(&inputs, Model::Reconstructed).unwrap_or_else(|e| panic!("{e}"));
        let inspector = inspect::Inspector::new(Default::default(), Default::default(), None);
        let general = harness::Inspected(std::sync::Arc::new(std::sync::Mutex::new(inspector)));
        let slow = run_inspected(&inputs, Model::Reconstructed, Some(&general), None)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(fast.1.cards, slow.1.cards, "case {case:?}: punched cards");
        assert_eq!(
            fast.0, slow.0,
            "case {case:?}: trajectory and simulated time"
        );
        assert!(fast.0[0].sim.is_some_and(|s| s.instructions > 60_000));
    }
}
