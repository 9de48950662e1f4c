//! `ibm650 run JOB --dump-drum FILE.dck` punches the drum as a load deck that reloads to the same
//! state: dump after SOAP II's example has run, reload the dump into a fresh machine, dump again;
//! the two dumps are identical. `ibm650 deck list` shows the load-card fields of the dump.

mod common;

use common::{ibm650, job, stderr, stdout, Scratch};

#[test]
fn dump_reload_dump_is_identical() {
    kit::require!("soap2_example1/input/soap/soapII.dck");
    let s = Scratch::new("dump");
    let first = s.join("first.dck");
    let o = ibm650(&[
        &"run",
        &job("soap2_example1.toml"),
        &"--out",
        &s.join("out"),
        &"--dump-drum",
        &first,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let reload = s.write(
        "reload.toml",
        "[[step]]\nname = \"reload the dump\"\nreader = { decks = [\"first.dck\"], wiring = \"8word\" }\nstorage_entry = \"7019519999\"\nstart = 8000\nexpect = { stop = \"hopper-empty\", address = 8000 }\n",
    );
    let second = s.join("second.dck");
    let o = ibm650(&[&"run", &reload, &"--dump-drum", &second, &"--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    // 1990 cards (2000 words less the read band 1951-1960), each read and obeyed: RD, LDD, STD.
    assert_eq!(v["steps"][0]["instructions"], 3 * 1990 + 1);
    let a = std::fs::read(&first).unwrap();
    let b = std::fs::read(&second).unwrap();
    assert_eq!(a.iter().filter(|&&c| c == b'\n').count(), 1990);
    assert!(a == b, "the reloaded drum dumps differently");
    // SOAP II's own code is in the dump (it was loaded in step 1 and is not cleared).
    let o = ibm650(&[&"deck", &"list", &first]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).lines().count() >= 1990);
}
