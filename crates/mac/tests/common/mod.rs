//! Helpers shared by the compiler's integration tests: assembling generated code with the host
//! SOAP II and checking it is clean, and the independent f64 reference for the drag example.

#![allow(dead_code)] // each test file uses some of these

/// Assemble generated SOAP code with the project's SOAP II and check it is clean: no halt, no
/// error or warning, and every label (generated `Ng`, statement `Ns`) has an instruction.
pub fn assemble_clean(soap_source: &str) -> soap::Assembly {
    let asm = soap::assemble(soap_source, &soap::Options::default());
    for sym in &asm.symbols {
        let n = sym.name.trim();
        let label = n.starts_with(|c: char| c.is_ascii_digit()) && !n.starts_with('0');
        assert!(!label || sym.located, "label {n} has no instruction");
    }
    let problems: Vec<String> = asm
        .diagnostics
        .iter()
        .filter(|d| d.severity != soap::Severity::Note)
        .map(|d| d.to_string())
        .collect();
    assert!(
        asm.halt.is_none() && problems.is_empty(),
        "SOAP II: {problems:#?}"
    );
    asm
}

/// drag.mac's flight by classical RK4 in f64 with the program's step (0.02 s): the state
/// (t, x, y, vx, vy) every 0.1 s, until y < 0. Independent of Gill's form and of 8 digits.
pub fn drag_rk4_f64() -> Vec<[f64; 5]> {
    let (k, g, h) = (0.0025, 32.174, 0.02);
    let f = |s: [f64; 4]| {
        let v = (s[2] * s[2] + s[3] * s[3]).sqrt();
        [s[2], s[3], -k * v * s[2], -k * v * s[3] - g]
    };
    let add = |a: [f64; 4], b: [f64; 4], c: f64| {
        [
            a[0] + c * b[0],
            a[1] + c * b[1],
            a[2] + c * b[2],
            a[3] + c * b[3],
        ]
    };
    let mut s = [0.0, 0.0, 70.710678, 70.710678];
    let mut t = 0.0;
    let mut out = vec![[t, s[0], s[1], s[2], s[3]]];
    loop {
        for _ in 0..5 {
            let k1 = f(s);
            let k2 = f(add(s, k1, h / 2.0));
            let k3 = f(add(s, k2, h / 2.0));
            let k4 = f(add(s, k3, h));
            for i in 0..4 {
                s[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            t += h;
        }
        out.push([t, s[0], s[1], s[2], s[3]]);
        if s[1] < 0.0 {
            return out;
        }
    }
}
