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
            &v[k][..6],
            &[ni, tv, um[k], 1.27e-5, 0.03491, 0.0],
            "case {case}"
        );
    }
    assert_eq!(v[4], [0.0; 8]);
}
