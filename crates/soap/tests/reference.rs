//! Byte-for-byte comparison with SOAP II run on SIMH (the kit's reference outputs): the kit
//! example, SOAP II assembling its own source, and every case of `soap-cases`.

use std::path::Path;

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()))
}

/// Asserts equality, reporting the first differing line of both texts.
fn assert_same(what: &str, ours: &[u8], reference: &[u8]) {
    if ours == reference {
        return;
    }
    let o: Vec<&[u8]> = ours.split(|&b| b == b'\n').collect();
    let r: Vec<&[u8]> = reference.split(|&b| b == b'\n').collect();
    let n = o
        .iter()
        .zip(&r)
        .position(|(a, b)| a != b)
        .unwrap_or(o.len().min(r.len()));
    let show = |v: &Vec<&[u8]>| {
        v.get(n)
            .map(|l| format!("{:?}", String::from_utf8_lossy(l)))
            .unwrap_or_else(|| "<end of file>".into())
    };
    panic!(
        "{what}: first difference at line {} (ours {} bytes / {} lines, reference {} bytes / {} lines)\n  ours:      {}\n  reference: {}",
        n + 1,
        ours.len(),
        o.len(),
        reference.len(),
        r.len(),
        show(&o),
        show(&r)
    );
}

fn assemble_file(src: &Path) -> soap::Assembly {
    let text = String::from_utf8_lossy(&read(src)).into_owned();
    let opts = soap::Options {
        file_name: src.display().to_string(),
        ..Default::default()
    };
    soap::assemble(&text, &opts)
}

fn check_case(name: &str) {
    let dir = kit::require!(&format!("soap-cases/{name}"));
    let asm = assemble_file(&dir.join("src.txt"));
    assert_same(
        &format!("{name}/deck_out.dck"),
        asm.deck_text().as_bytes(),
        &read(&dir.join("deck_out.dck")),
    );
    assert_same(
        &format!("{name}/print.txt"),
        asm.print_text().as_bytes(),
        &read(&dir.join("print.txt")),
    );
    let how = String::from_utf8_lossy(&read(&dir.join("how.txt"))).into_owned();
    let end = asm.simh_end.clone().expect("SIMH end message");
    assert!(
        how.contains(&format!("(last SIMH stop message): {end}")),
        "{name}: SIMH end message {end:?}"
    );
    let expected_halt = if how.contains("STOP  0111") {
        Some(111)
    } else if how.contains("STOP  0222") {
        Some(222)
    } else {
        None
    };
    assert_eq!(
        asm.halt.as_ref().and_then(|h| h.kind.stop_code()),
        expected_halt,
        "{name}: halt"
    );
}

#[test]
fn example1_deck_and_print() {
    let src = kit::require!("soap2_example1/input/soap/soap_example_1_src.txt");
    let deck = kit::require!("soap2_example1/output/deck_out.dck");
    let print = kit::require!("soap2_example1/output/print.txt");
    let asm = assemble_file(&src);
    assert!(asm.halt.is_none());
    let stats = kit::require!("soap2_example1/STATS.md");
    let stats = String::from_utf8_lossy(&read(&stats)).into_owned();
    let end = asm.simh_end.clone().unwrap();
    assert!(
        stats.contains(&format!("| Assemble source deck | {end} |")),
        "{end}"
    );
    assert_same(
        "example deck_out.dck",
        asm.deck_text().as_bytes(),
        &read(&deck),
    );
    // print.txt continues with the run stage's 8WORD punch lines after SOAP's listing.
    let reference = read(&print);
    let ours = asm.print_text();
    assert!(reference.len() > ours.len());
    assert_same(
        "example print.txt (SOAP part)",
        ours.as_bytes(),
        &reference[..ours.len()],
    );
    assert!(
        !reference[ours.len()..].starts_with(b" "),
        "SOAP part must end where the run output begins"
    );
}

#[test]
fn self_assembly_deck() {
    let src = kit::require!("soap2_build_from_source/input/soap/soap_src.txt");
    let deck = kit::require!("soap2_build_from_source/output/deck_out.dck");
    let asm = assemble_file(&src);
    assert!(asm.halt.is_none());
    let stats = kit::require!("soap2_build_from_source/STATS.md");
    let stats = String::from_utf8_lossy(&read(&stats)).into_owned();
    let end = asm.simh_end.clone().unwrap();
    assert!(stats.contains(&format!("|  | {end} |")), "{end}");
    assert_same(
        "soap_src deck_out.dck",
        asm.deck_text().as_bytes(),
        &read(&deck),
    );
}

#[test]
fn self_assembly_print() {
    let src = kit::require!("soap2_build_from_source/input/soap/soap_src.txt");
    let print = kit::require!("soap2_build_from_source/output/print.txt");
    let asm = assemble_file(&src);
    assert_same(
        "soap_src print.txt",
        asm.print_text().as_bytes(),
        &read(&print),
    );
}

macro_rules! cases {
    ($($name:ident),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                check_case(stringify!($name));
            }
        )*
    };
}

cases!(
    comments_signs,
    errors_drum_full,
    errors_ops,
    errors_sym_full,
    opt_basic,
    opt_branch_shift,
    opt_collisions,
    opt_index_core,
    pat_reload,
    pseudo_bop,
    pseudo_hed_alf,
    pseudo_pat,
    pseudo_reg_equ_syn,
    quirk_numeric_fields,
    quirk_syn_core,
    quirk_uppercase,
    reloc_type2,
);

#[test]
fn every_case_folder_is_tested() {
    let Some(dir) = kit::folder("soap-cases") else {
        return;
    };
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_dir())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names.len(), 17, "soap-cases: {names:?}");
}
