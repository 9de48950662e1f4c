//! `harness::study`: the emulator's study trajectories against the native 8-digit model, the
//! figures as SVG (parsed: one polyline per curve, one circle per point, counted independently
//! from the burnout table), grid files and their errors.

use harness::study::{self, figures, End, Grid};
use harness::Engine;
use reference::Model;

fn coarse() -> Grid {
    Grid {
        n_i: vec![1.5, 2.0, 3.0],
        tv: vec![1.0, 16.0],
        um_deg: vec![6.0, 20.0, 45.0, 90.0],
    }
}

/// Units of the 8th significant digit between a and b, on the scale of the larger.
fn units_8th(a: f64, b: f64) -> f64 {
    if a == b {
        return 0.0;
    }
    let scale = a.abs().max(b.abs());
    let unit = 10f64.powf(scale.log10().floor() - 7.0);
    (a - b).abs() / unit
}

#[test]
fn every_emulator_study_trajectory_agrees_with_the_native_8_digit_model() {
    // The native 8-digit engine runs the program with the library's own SIN, COS and EXP
    // (`reference::library`), so the two should agree to the last digit; the acceptance bound
    // is 2 units of the 8th significant digit on every punched value, Um = 90° included.
    let grid = coarse();
    let mut worst = (0.0, String::new());
    let mut values = 0;
    let mut within_2 = 0;
    let mut identical = 0;
    for i in grid.points() {
        let emu = harness::engine::compute(Engine::Emulator, &[i], Model::Reconstructed)
            .unwrap_or_else(|e| panic!("{i:?}: {e}"))
            .remove(0);
        let nat = harness::engine::native(&i, Model::Reconstructed, true).unwrap();
        let (e, n) = (&emu.trajectory, &nat.trajectory);
        assert_eq!(e.outcome, n.outcome, "{i:?}");
        assert_eq!(e.rows.len(), n.rows.len(), "{i:?}: interval count");
        assert_eq!(e.tilt_end_t(), n.tilt_end_t(), "{i:?}: the star");
        let same_gamma_b = e.gamma_burnout == n.gamma_burnout
            || (e.gamma_burnout.is_nan() && n.gamma_burnout.is_nan());
        identical += usize::from(e.rows == n.rows && e.n_l_max == n.n_l_max && same_gamma_b);
        for (a, b) in e.rows.iter().zip(&n.rows) {
            assert_eq!(a.t, b.t);
            for k in 0..harness::agree::QUANTITIES.len() {
                let (x, y) = (
                    harness::agree::quantity(a, k),
                    harness::agree::quantity(b, k),
                );
                let u = units_8th(x, y);
                values += 1;
                within_2 += usize::from(u <= 2.0);
                if u > worst.0 {
                    worst = (
                        u,
                        format!(
                            "{i:?} T = {} {}: {x} vs {y}",
                            a.t,
                            harness::agree::QUANTITIES[k]
                        ),
                    );
                }
            }
        }
    }
    let points = grid.points().len();
    eprintln!(
        "{within_2} of {values} values within 2 units of the 8th digit; worst {:.1} units {}; \
         {identical} of {points} trajectories identical",
        worst.0, worst.1
    );
    assert!(values > 1000);
    assert!(grid.um_deg.contains(&90.0));
    assert_eq!(
        within_2, values,
        "worst {:.1} units at {}",
        worst.0, worst.1
    );
    // Stronger than the bound, and what the port is for: every trajectory digit for digit.
    assert_eq!(
        identical, points,
        "trajectories not identical to the last digit"
    );
}

/// Elements `tag` of the SVG (which must parse as XML) with attribute `attr` = `value`, if given.
fn count(svg: &str, tag: &str, attr: Option<(&str, &str)>) -> usize {
    let doc = roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("invalid SVG: {e}"));
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    doc.descendants()
        .filter(|n| n.tag_name().name() == tag)
        .filter(|n| match attr {
            Some((a, v)) => n.attribute(a) == Some(v),
            None => true,
        })
        .count()
}

#[test]
fn figures_are_valid_svg_with_one_curve_per_n_i_and_one_point_per_trajectory() {
    let s = study::run(
        &Grid::thesis(),
        Engine::NativeF64,
        Model::Reconstructed,
        0,
        &|| {},
    )
    .unwrap();
    let figs = figures::all(&s);
    let numbers: Vec<u32> = figs.iter().map(|f| f.number).collect();
    assert_eq!(numbers, (5..=31).collect::<Vec<_>>());
    for f in &figs {
        let curves = count(&f.svg, "polyline", Some(("stroke-width", "2")));
        assert_eq!(curves, f.series_count(), "Fig. {}", f.number);
        assert_eq!(
            count(&f.svg, "circle", None),
            f.point_count(),
            "Fig. {}",
            f.number
        );
        assert!(
            f.svg.contains(&f.caption.replace('&', "&amp;")),
            "Fig. {}",
            f.number
        );
        assert!(f.point_count() > 0, "Fig. {} is empty", f.number);
    }
    // Figs. 7-26: one curve per n_i reaching burnout at that Tv, one point per trajectory
    for first in [7, 11, 15, 19, 23] {
        for (j, tv) in figures::FIGURE_TV.iter().enumerate() {
            let f = &figs[first + j - 5];
            let burnt: Vec<_> = s
                .rows
                .iter()
                .filter(|r| r.tv == *tv && r.end == End::Burnout)
                .collect();
            let mut nis: Vec<String> = burnt.iter().map(|r| r.n_i.to_string()).collect();
            nis.dedup();
            assert_eq!(f.series_count(), nis.len(), "Fig. {}", f.number);
            assert_eq!(f.point_count(), burnt.len(), "Fig. {}", f.number);
        }
    }
    // the thesis: no burnout for n_i = 1.5 at Tv = 1 s ("heads back towards the earth")
    assert_eq!(figs[15 - 5].series_count(), 3);
}

#[test]
fn grid_files_and_their_errors() {
    let g = Grid::from_toml("n_i = [2.0, 3]\ntv = [8]\num = [10, 90]\n", "g.toml").unwrap();
    assert_eq!(g.points().len(), 4);
    let e = Grid::from_toml("n_i = [2.0]\ntv = [8]\n", "g.toml").unwrap_err();
    assert!(
        e.to_string().contains("g.toml") && e.to_string().contains("um"),
        "{e}"
    );
    let e = Grid::from_toml("n_i = [2.0]\ntv = [8]\num = []\n", "g.toml").unwrap_err();
    assert!(e.to_string().contains("lists no value"), "{e}");
    let e = Grid::from_toml("n_i = [1.0]\ntv = [8]\num = [10]\n", "g.toml")
        .unwrap()
        .validate()
        .unwrap_err();
    assert!(e.to_string().contains("n_i = 1"), "{e}");
    assert!(
        matches!(
            e,
            harness::Error::Grid(study::GridError::Point { n_i, .. }) if n_i == 1.0
        ),
        "{e:?}"
    );
    let e = Grid::from_toml("n_i = [2.0]\ntv = [8]\num = []\n", "g.toml").unwrap_err();
    assert!(
        matches!(
            e,
            harness::Error::Grid(study::GridError::Empty { key: "um", .. })
        ),
        "{e:?}"
    );
    let e = Grid::from_toml("n_i = [2.0\n", "g.toml").unwrap_err();
    assert!(
        matches!(e, harness::Error::Grid(study::GridError::Syntax { .. })),
        "{e:?}"
    );
    assert!(e.to_string().starts_with("grid: g.toml: "), "{e}");
    let e = Grid::load(std::path::Path::new("/nonexistent/g.toml")).unwrap_err();
    assert!(
        matches!(e, harness::Error::Grid(study::GridError::Read { .. })),
        "{e:?}"
    );
    assert!(e.to_string().contains("/nonexistent/g.toml"), "{e}");
    assert_eq!(Grid::thesis().points().len(), 756);
}

#[test]
fn crossings_interpolate_linearly_and_count_a_grid_hit_once() {
    let s = study::run(
        &Grid {
            n_i: vec![2.0],
            tv: vec![8.0],
            um_deg: vec![10.0, 20.0, 30.0, 40.0],
        },
        Engine::NativeF64,
        Model::Reconstructed,
        1,
        &|| {},
    )
    .unwrap();
    let rows: Vec<_> = s.rows.iter().collect();
    let g20 = rows[1].gamma_b.unwrap();
    let hit = figures::crossings(&rows, g20);
    assert_eq!(hit.len(), 1);
    assert_eq!(hit[0].0, 20.0);
    let mid = 0.5 * (rows[1].gamma_b.unwrap() + rows[2].gamma_b.unwrap());
    let c = figures::crossings(&rows, mid);
    assert_eq!(c.len(), 1);
    assert!(c[0].0 > 20.0 && c[0].0 < 30.0);
}
