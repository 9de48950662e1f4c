//! The thesis's figures from a study, as SVG (plotters), numbered and titled as the thesis's
//! (Chapter 6): burnout V_b, Y_b, E_b, γ_b against Um (Figs. 5–18), V_D over the ballistic
//! coefficient against γ_b (19–22), the largest lift load factor against Um (23–26), the tilt
//! time for γ_b = 30° against n_i (27), and the maximum-energy optimisation (28–31).
//!
//! Derived values (Figs. 27–31) come from the grid by linear interpolation in Um between
//! neighbouring grid points (no extra runs): [`crossings`].

use plotters::prelude::*;

use super::{BurnoutRow, End, Study};

/// The vertical flight times the thesis draws one figure for (Figs. 7–26).
pub const FIGURE_TV: [f64; 4] = [1.0, 8.0, 16.0, 24.0];
/// The n_i of the optimisation figures 28, 29 and 30 (the thesis has none for 1.5: "burnout
/// energy is extremely sensitive to Tv and Um").
pub const OPTIMISED_NI: [f64; 3] = [2.0, 2.5, 3.0];
/// The burnout angles of the optimisation, degrees.
pub fn optimised_gamma() -> Vec<f64> {
    (1..=16).map(|k| 5.0 * k as f64).collect()
}

/// One curve.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Its legend.
    pub label: String,
    /// Its points, in drawing order.
    pub points: Vec<(f64, f64)>,
}

/// One chart of a figure (figures 28–31 stack two or three).
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// The y axis label, with its unit.
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
}

/// A figure: its number, caption, axes and curves, and the SVG drawn from them.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// The thesis's figure number.
    pub number: u32,
    /// The caption, in the thesis's words.
    pub caption: String,
    /// The x axis label, with its unit.
    pub x_label: String,
    /// The charts, top to bottom.
    pub panels: Vec<Panel>,
    /// How the values were found, when not read off the table (Figs. 27–31).
    pub note: Option<String>,
    /// The SVG text.
    pub svg: String,
}

impl Figure {
    /// `figNN.svg`.
    pub fn file_name(&self) -> String {
        format!("fig{:02}.svg", self.number)
    }

    /// Curves over all panels.
    pub fn series_count(&self) -> usize {
        self.panels.iter().map(|p| p.series.len()).sum()
    }

    /// Points over all curves.
    pub fn point_count(&self) -> usize {
        self.panels
            .iter()
            .flat_map(|p| &p.series)
            .map(|s| s.points.len())
            .sum()
    }
}

fn burnt(study: &Study) -> impl Iterator<Item = &BurnoutRow> {
    study.rows.iter().filter(|r| r.end == End::Burnout)
}

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

/// The burnout rows of one (n_i, Tv), in Um order.
fn curve(study: &Study, n_i: f64, tv: f64) -> Vec<&BurnoutRow> {
    let mut v: Vec<&BurnoutRow> = burnt(study)
        .filter(|r| same(r.n_i, n_i) && same(r.tv, tv))
        .collect();
    v.sort_by(|a, b| a.um_deg.total_cmp(&b.um_deg));
    v
}

fn series_per_ni(
    study: &Study,
    tv: f64,
    xy: impl Fn(&BurnoutRow) -> Option<(f64, f64)>,
    label: impl Fn(f64) -> String,
) -> Vec<Series> {
    study
        .grid
        .n_i
        .iter()
        .map(|&n| Series {
            label: label(n),
            points: curve(study, n, tv).into_iter().filter_map(&xy).collect(),
        })
        .filter(|s| !s.points.is_empty())
        .collect()
}

fn tv_words(tv: f64) -> String {
    if same(tv, 1.0) {
        "1 second".into()
    } else {
        format!("{tv} seconds")
    }
}

/// Where γ_b crosses `gamma` along Um for one (n_i, Tv) curve: at each crossing between two
/// neighbouring grid points, every other column of the rows interpolated linearly in Um.
/// Returns (Um, row-with-interpolated-values) per crossing.
pub fn crossings(rows: &[&BurnoutRow], gamma: f64) -> Vec<(f64, BurnoutRow)> {
    let mut out = Vec::new();
    for (k, w) in rows.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        let (Some(ga), Some(gb)) = (a.gamma_b, b.gamma_b) else {
            continue;
        };
        if (ga - gamma) * (gb - gamma) > 0.0 || ga == gb {
            continue;
        }
        // a crossing exactly at a grid point is counted once, by the window it starts
        if gb == gamma && k + 2 < rows.len() {
            continue;
        }
        let f = (gamma - ga) / (gb - ga);
        let lerp = |x: Option<f64>, y: Option<f64>| Some(x? + f * (y? - x?));
        let um = a.um_deg + f * (b.um_deg - a.um_deg);
        let mut r = a.clone();
        r.um_deg = um;
        r.gamma_b = Some(gamma);
        r.v_b = lerp(a.v_b, b.v_b);
        r.y_b = lerp(a.y_b, b.y_b);
        r.e_b = lerp(a.e_b, b.e_b);
        r.tilt_s = lerp(a.tilt_s, b.tilt_s);
        r.n_l_max = lerp(a.n_l_max, b.n_l_max);
        out.push((um, r));
    }
    out
}

/// For one n_i and burnout angle: the (Tv, Um) of the grid's largest burnout energy with that
/// γ_b, interpolated in Um along each Tv; `None` when no Tv reaches that γ_b.
pub fn max_energy(study: &Study, n_i: f64, gamma: f64) -> Option<BurnoutRow> {
    study
        .grid
        .tv
        .iter()
        .flat_map(|&tv| crossings(&curve(study, n_i, tv), gamma))
        .map(|(_, r)| r)
        .filter(|r| r.e_b.is_some())
        .max_by(|a, b| a.e_b.unwrap_or(0.0).total_cmp(&b.e_b.unwrap_or(0.0)))
}

fn fig(number: u32, caption: String, x_label: &str, panels: Vec<Panel>) -> Figure {
    let mut f = Figure {
        number,
        caption,
        x_label: x_label.into(),
        panels,
        note: None,
        svg: String::new(),
    };
    f.svg = draw(&f);
    f
}

fn with_note(mut f: Figure, note: &str) -> Figure {
    f.note = Some(note.into());
    f
}

/// Curve colours: distinct on white and in print.
const COLORS: [RGBColor; 7] = [
    RGBColor(0x1f, 0x4e, 0xb4),
    RGBColor(0xc8, 0x1e, 0x1e),
    RGBColor(0x1a, 0x8c, 0x2e),
    RGBColor(0x00, 0x00, 0x00),
    RGBColor(0x9b, 0x30, 0xb0),
    RGBColor(0xe0, 0x7b, 0x00),
    RGBColor(0x6e, 0x4a, 0x2a),
];

const UM_LABEL: &str = "Um, maximum programmed tilt angle (deg)";
const GAMMA_LABEL: &str = "γb, burnout flight-path angle (deg)";

/// Every figure of the study, in number order.
pub fn all(study: &Study) -> Vec<Figure> {
    let ni_label = |n: f64| format!("ni = {n:.1}");
    let mut out = Vec::new();
    // Figs. 5, 6: V_b, two vertical flight times each
    for (number, tvs) in [(5, [1.0, 8.0]), (6, [16.0, 24.0])] {
        let panels = tvs
            .iter()
            .map(|&tv| Panel {
                y_label: format!("Vb, burnout velocity (ft/s), Tv = {tv} s"),
                series: series_per_ni(study, tv, |r| Some((r.um_deg, r.v_b?)), ni_label),
            })
            .collect();
        out.push(fig(
            number,
            format!(
                "Fig. {number} Variation of Vb with Um for various values of ni at a Tv of {} and {}.",
                tv_words(tvs[0]),
                tv_words(tvs[1])
            ),
            UM_LABEL,
            panels,
        ));
    }
    type Pick = fn(&BurnoutRow) -> Option<(f64, f64)>;
    let per_tv: [(u32, &str, &str, &str, Pick); 5] = [
        (7, "Variation of Yb with Um", "Yb, burnout altitude (ft)", UM_LABEL, |r| {
            Some((r.um_deg, r.y_b?))
        }),
        (11, "Variation of Eb with Um", "Eb, burnout specific energy (ft²/s²)", UM_LABEL, |r| {
            Some((r.um_deg, r.e_b?))
        }),
        (15, "Variation of γb with Um", "γb, burnout flight-path angle (deg)", UM_LABEL, |r| {
            Some((r.um_deg, r.gamma_b?))
        }),
        (
            19,
            "Drag velocity loss as a function of γb",
            "VD / (Wi/(CD0·A)), drag velocity loss per unit ballistic coefficient ((ft/s)/(lb/ft²))",
            GAMMA_LABEL,
            |r| Some((r.gamma_b?, r.v_d_over_bc?)),
        ),
        (
            23,
            "Variation of maximum lift load factor with Um",
            "nL, maximum lift load factor (g)",
            UM_LABEL,
            |r| Some((r.um_deg, r.n_l_max?)),
        ),
    ];
    for (first, what, y_label, x_label, pick) in per_tv {
        for (k, &tv) in FIGURE_TV.iter().enumerate() {
            let number = first + k as u32;
            out.push(fig(
                number,
                format!(
                    "Fig. {number} {what} for various values of ni at a Tv of {}.",
                    tv_words(tv)
                ),
                x_label,
                vec![Panel {
                    y_label: y_label.into(),
                    series: series_per_ni(study, tv, pick, ni_label),
                }],
            ));
        }
    }
    out.push(with_note(
        fig(
            27,
            "Fig. 27 Tilt time required to obtain a γb of 30° as a function of ni.".into(),
            "ni, initial thrust-to-weight ratio",
            vec![Panel {
                y_label: "tilt time, Tv to the end of the tilt (s)".into(),
                series: FIGURE_TV
                    .iter()
                    .map(|&tv| Series {
                        label: format!("Tv = {tv} s"),
                        points: study
                            .grid
                            .n_i
                            .iter()
                            .filter_map(|&n| {
                                let c = crossings(&curve(study, n, tv), 30.0);
                                Some((n, c.first()?.1.tilt_s?))
                            })
                            .collect(),
                    })
                    .filter(|s| !s.points.is_empty())
                    .collect(),
            }],
        ),
        "Interpolated linearly in Um between the two grid trajectories whose γb bracket 30° \
         (the first crossing along Um); no extra runs.",
    ));
    let opt_note = "For each γb, along every Tv of the grid the Um giving that γb is \
                    interpolated linearly between neighbouring grid trajectories, with Eb, Vb \
                    and Yb; the Tv (and its Um) with the largest Eb is kept. No extra runs.";
    let optimum = |n: f64| -> Vec<BurnoutRow> {
        optimised_gamma()
            .into_iter()
            .filter_map(|g| max_energy(study, n, g))
            .collect()
    };
    for (k, &n) in OPTIMISED_NI.iter().enumerate() {
        let number = 28 + k as u32;
        let best = optimum(n);
        let one = |label: &str, pick: fn(&BurnoutRow) -> Option<f64>| Series {
            label: label.into(),
            points: best
                .iter()
                .filter_map(|r| Some((r.gamma_b?, pick(r)?)))
                .collect(),
        };
        out.push(with_note(
            fig(
                number,
                format!(
                    "Fig. {number} Values of Um and Tv required to obtain a specified γb under \
                     maximum energy conditions for ni of {n:.1}."
                ),
                GAMMA_LABEL,
                vec![
                    Panel {
                        y_label: "Um at maximum energy (deg)".into(),
                        series: vec![one("Um", |r| Some(r.um_deg))],
                    },
                    Panel {
                        y_label: "Tv at maximum energy (s)".into(),
                        series: vec![one("Tv", |r| Some(r.tv))],
                    },
                    Panel {
                        y_label: "Eb, maximum burnout energy (ft²/s²)".into(),
                        series: vec![one("Eb", |r| r.e_b)],
                    },
                ],
            ),
            opt_note,
        ));
    }
    let per_ni = |pick: fn(&BurnoutRow) -> Option<f64>| -> Vec<Series> {
        OPTIMISED_NI
            .iter()
            .map(|&n| Series {
                label: ni_label(n),
                points: optimum(n)
                    .iter()
                    .filter_map(|r| Some((r.gamma_b?, pick(r)?)))
                    .collect(),
            })
            .collect()
    };
    out.push(with_note(
        fig(
            31,
            "Fig. 31 Values of Yb and Vb at maximum energy.".into(),
            GAMMA_LABEL,
            vec![
                Panel {
                    y_label: "Vb at maximum energy (ft/s)".into(),
                    series: per_ni(|r| r.v_b),
                },
                Panel {
                    y_label: "Yb at maximum energy (ft)".into(),
                    series: per_ni(|r| r.y_b),
                },
            ],
        ),
        opt_note,
    ));
    out
}

/// A tick label: plain with the digits the range needs, scientific from 1e5 up (energies).
fn tick_label(v: f64, range: f64) -> String {
    if range >= 1e5 {
        format!("{v:.3e}")
    } else if range >= 100.0 {
        format!("{v:.0}")
    } else if range >= 1.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.3}")
    }
}

/// The axis range of a panel's points, padded by 5 % (a unit range when empty or flat).
fn bounds(points: impl Iterator<Item = (f64, f64)>) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (x, y) in points {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    let pad = |a: f64, b: f64| {
        if !a.is_finite() {
            (0.0, 1.0)
        } else if a == b {
            (a - 1.0, b + 1.0)
        } else {
            let d = 0.05 * (b - a);
            (a - d, b + d)
        }
    };
    (pad(x0, x1), pad(y0, y1))
}

/// Draw a figure: its caption as the title, one chart per panel, each curve a line through
/// circles at its points, a legend; each curve is one `<polyline>` of stroke width 2 (axes and
/// ticks have width 1) and each point one `<circle>` (the legend marks are rectangles), which
/// the tests count.
fn draw(f: &Figure) -> String {
    let mut svg = String::new();
    let height = 420 * f.panels.len() as u32 + 60;
    let result = (|| -> Result<(), Box<dyn std::error::Error + '_>> {
        let root = SVGBackend::with_string(&mut svg, (860, height)).into_drawing_area();
        root.fill(&WHITE)?;
        let root = root.titled(&f.caption, ("sans-serif", 16))?;
        let areas = root.split_evenly((f.panels.len().max(1), 1));
        for (area, panel) in areas.iter().zip(&f.panels) {
            let ((x0, x1), (y0, y1)) =
                bounds(panel.series.iter().flat_map(|s| s.points.iter().copied()));
            let mut chart = ChartBuilder::on(area)
                .margin(12)
                .x_label_area_size(42)
                .y_label_area_size(80)
                .build_cartesian_2d(x0..x1, y0..y1)?;
            chart
                .configure_mesh()
                .x_desc(f.x_label.as_str())
                .y_desc(panel.y_label.as_str())
                .disable_mesh()
                .y_label_formatter(&|v| tick_label(*v, y0.abs().max(y1.abs())))
                .x_label_formatter(&|v| tick_label(*v, x0.abs().max(x1.abs())))
                .draw()?;
            for (k, s) in panel.series.iter().enumerate() {
                let color = COLORS[k % COLORS.len()].to_rgba();
                chart
                    .draw_series(LineSeries::new(s.points.clone(), color.stroke_width(2)))?
                    .label(s.label.as_str())
                    .legend(move |(x, y)| {
                        Rectangle::new([(x, y - 4), (x + 16, y + 4)], color.filled())
                    });
                chart.draw_series(s.points.iter().map(|&p| Circle::new(p, 3, color.filled())))?;
            }
            if !panel.series.is_empty() {
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::UpperRight)
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .draw()?;
            }
        }
        root.present()?;
        Ok(())
    })();
    if let Err(e) = result {
        return format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\"><text>{}: {}</text></svg>\n",
            f.caption,
            e.to_string().replace('<', "&lt;")
        );
    }
    svg
}
