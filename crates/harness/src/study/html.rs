//! `index.html`: every figure of a study with its caption, and the burnout table; a plain
//! page that opens from disk (the figures are the `figNN.svg` files beside it).

use super::figures::Figure;
use super::{Study, CSV_COLUMNS};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page.
pub fn index(study: &Study, figures: &[Figure]) -> String {
    let mut h = String::new();
    h.push_str(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>The Jayne–Wilkinson study, recomputed</title>\n<style>\n\
         body { font-family: sans-serif; max-width: 960px; margin: 2em auto; }\n\
         figure { margin: 2em 0; } figure img { width: 100%; border: 1px solid #ccc; }\n\
         figcaption { font-style: italic; } .note { font-size: 90%; color: #444; }\n\
         table { border-collapse: collapse; font-size: 75%; } td, th { border: 1px solid #ccc; \
         padding: 2px 4px; text-align: right; }\n</style>\n</head>\n<body>\n",
    );
    h.push_str("<h1>The Jayne–Wilkinson study (MIT, 1961), recomputed</h1>\n");
    h.push_str(&format!(
        "<p>{}. Model: {}. Table: <a href=\"burnout.csv\">burnout.csv</a>, \
         <a href=\"burnout.json\">burnout.json</a>.</p>\n",
        escape(&study.summary()),
        escape(study.model.name())
    ));
    h.push_str("<h2>Figures</h2>\n<ul>\n");
    for f in figures {
        h.push_str(&format!(
            "<li><a href=\"#fig{n}\">{}</a></li>\n",
            escape(&f.caption),
            n = f.number
        ));
    }
    h.push_str("</ul>\n");
    for f in figures {
        h.push_str(&format!(
            "<figure id=\"fig{n}\">\n<img src=\"{file}\" alt=\"{cap}\">\n<figcaption>{cap}</figcaption>\n",
            n = f.number,
            file = f.file_name(),
            cap = escape(&f.caption)
        ));
        if let Some(note) = &f.note {
            h.push_str(&format!("<p class=\"note\">{}</p>\n", escape(note)));
        }
        h.push_str("</figure>\n");
    }
    h.push_str("<h2>Burnout table</h2>\n<table>\n<tr>");
    for c in CSV_COLUMNS {
        h.push_str(&format!("<th>{}</th>", escape(c)));
    }
    h.push_str("</tr>\n");
    if let Ok(csv) = study.csv() {
        let mut r = csv::Reader::from_reader(csv.as_bytes());
        for rec in r.records().flatten() {
            h.push_str("<tr>");
            for field in rec.iter() {
                let shown = field
                    .parse::<f64>()
                    .ok()
                    .filter(|_| field.contains('.'))
                    // 8 significant digits, as the 650 punched them
                    .and_then(|v| format!("{v:.7e}").parse::<f64>().ok())
                    .map(|v| v.to_string())
                    .unwrap_or_else(|| field.to_string());
                h.push_str(&format!("<td>{}</td>", escape(&shown)));
            }
            h.push_str("</tr>\n");
        }
    }
    h.push_str("</table>\n</body>\n</html>\n");
    h
}
