//! The documents' results against fresh runs (`cosim docs --check`), the
//! block rewriting, and the worked numbers at x0 against a hand derivation
//! from the paper's tables.

mod common;

use std::collections::BTreeMap;
use std::path::Path;

use cogiro_cosim::cogiro::docs::{self, Fmus, StiffnessAtX0, DOCUMENTS};

/// Every results block of README.md, docs/model.md, docs/tuning.md and
/// master/README.md is what a fresh run of the built FMUs gives: a change of
/// the code, a preset (`presets/tuned.txt`) or the FMUs that moves a stated
/// figure fails here until `cosim docs` writes it.
#[test]
fn committed_results_are_those_of_a_fresh_run() {
    let (plant, controller) = common::require_cogiro_fmus();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .canonicalize()
        .expect("the workspace root");
    let blocks = docs::measure(&Fmus { plant, controller }).expect("the runs of cosim docs");
    let stale = docs::update_with(&root, &blocks, true).expect("the documents' blocks");
    let report: String = stale.iter().map(|d| d.to_string()).collect();
    assert!(
        stale.is_empty(),
        "results in the documents differ from a fresh run (- committed, + fresh); \
         write them with `cargo run --release -p cogiro-cosim --bin cosim -- docs`:\n{report}"
    );
}

fn blocks(pairs: &[(&'static str, &str)]) -> BTreeMap<&'static str, String> {
    pairs.iter().map(|(k, v)| (*k, v.to_string())).collect()
}

#[test]
fn rewrite_replaces_inline_and_multiline_blocks_and_reports_the_changes() {
    let text = "a <!-- results:x -->old<!-- /results:x --> b\n<!-- results:t -->\n| 1 |\n<!-- /results:t -->\nend\n";
    let b = blocks(&[("x", "new"), ("t", "\n| 2 |\n")]);
    let (out, changes) = docs::rewrite(text, &b, "doc.md").unwrap();
    assert_eq!(
        out,
        "a <!-- results:x -->new<!-- /results:x --> b\n<!-- results:t -->\n| 2 |\n<!-- /results:t -->\nend\n"
    );
    let names: Vec<&str> = changes.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["x", "t"]);
    assert_eq!(
        (changes[0].old.as_str(), changes[0].new.as_str()),
        ("old", "new")
    );
    // Rewriting its own output changes nothing.
    let (again, changes) = docs::rewrite(&out, &b, "doc.md").unwrap();
    assert_eq!(again, out);
    assert!(changes.is_empty());
}

#[test]
fn rewrite_refuses_unknown_unterminated_and_nested_blocks() {
    let b = blocks(&[("x", "1")]);
    let err = |text: &str| docs::rewrite(text, &b, "doc.md").unwrap_err().to_string();
    let e = err("line\n<!-- results:y -->2<!-- /results:y -->");
    assert!(
        e.contains("doc.md:2") && e.contains("unknown results block 'y'"),
        "{e}"
    );
    let e = err("<!-- results:x -->2<!-- /results:z -->");
    assert!(e.contains("no end marker '<!-- /results:x -->'"), "{e}");
    let e = err("<!-- results:x -->2 <!-- results:x -->3<!-- /results:x -->");
    assert!(e.contains("holds another block"), "{e}");
    let e = err("<!-- results:x");
    assert!(e.contains("unterminated"), "{e}");
}

/// A check leaves the files alone and names the stale block; a rendered
/// block that no document holds is an error.
#[test]
fn update_checks_without_writing_and_refuses_a_lost_block() {
    let dir = tempfile::tempdir().unwrap();
    for doc in DOCUMENTS {
        let path = dir.path().join(doc);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, "no blocks\n").unwrap();
    }
    let readme = dir.path().join("README.md");
    std::fs::write(&readme, "x = <!-- results:x -->1<!-- /results:x -->\n").unwrap();
    let b = blocks(&[("x", "2")]);
    let stale = docs::update_with(dir.path(), &b, true).unwrap();
    assert_eq!(stale.len(), 1);
    let report = stale[0].to_string();
    assert!(
        report.contains("block 'x'") && report.contains("- 1") && report.contains("+ 2"),
        "{report}"
    );
    assert!(std::fs::read_to_string(&readme)
        .unwrap()
        .contains("-->1<!--"));
    docs::update_with(dir.path(), &b, false).unwrap();
    assert!(std::fs::read_to_string(&readme)
        .unwrap()
        .contains("-->2<!--"));
    assert!(docs::update_with(dir.path(), &b, true).unwrap().is_empty());
    let e = docs::update_with(dir.path(), &blocks(&[("x", "2"), ("lost", "3")]), true)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("no document holds the results block(s) lost"),
        "{e}"
    );
}

/// The worked numbers of docs/model.md section 5 against a hand derivation
/// from Tables 1-3 at x0 = (0, 0, 1.296 m, 0, 0, 0): the platform is not
/// rotated, so cable i runs from A_i to p + b_i, A_eq,zz = M + sum u_z^2 I_a / r^2
/// (the platform's mass matrix is M I in translation) and the vertical
/// damping is sum u_z^2 (F_c / epsilon + F_v) / r^2.
#[test]
fn worked_numbers_at_x0_match_a_hand_derivation() {
    // Table 1: exit points A_i and platform points b_i [m].
    let a = [
        [-7.5, -5.5, 6.0],
        [-7.5, -5.5, 6.0],
        [-7.5, 5.5, 6.0],
        [-7.5, 5.5, 6.0],
        [7.5, 5.5, 6.0],
        [7.5, 5.5, 6.0],
        [7.5, -5.5, 6.0],
        [7.5, -5.5, 6.0],
    ];
    let b = [
        [0.5, -0.5, 0.0],
        [-0.5, 0.5, 1.0],
        [-0.5, -0.5, 0.0],
        [0.5, 0.5, 1.0],
        [-0.5, 0.5, 0.0],
        [0.5, -0.5, 1.0],
        [0.5, 0.5, 0.0],
        [-0.5, -0.5, 1.0],
    ];
    let p = [0.0, 0.0, 1.296];
    let sum_uz2: f64 = (0..8)
        .map(|i| {
            let c: Vec<f64> = (0..3).map(|k| p[k] + b[i][k] - a[i][k]).collect();
            let l = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
            (c[2] / l).powi(2)
        })
        .sum();
    // Table 3 and Table 2 (M = 79 kg), epsilon = 0.05 rad/s.
    let (inertia, viscous, coulomb, ratio, mass, eps) = (0.0311, 0.02, 3.0, 0.0225, 79.0, 0.05);
    let reflected = inertia / (ratio * ratio);
    let x0 = StiffnessAtX0::compute();
    let close = |got: f64, want: f64, what: &str| {
        assert!(
            ((got - want) / want).abs() < 1e-12,
            "{what}: {got} against the hand derivation's {want}"
        )
    };
    close(x0.sum_uz2, sum_uz2, "sum of u_z^2");
    close(x0.coulomb_slope, coulomb / eps, "F_c / epsilon");
    close(
        x0.cable_damping,
        coulomb / eps / (ratio * ratio),
        "(F_c / epsilon) / r^2",
    );
    close(x0.reflected_inertia, reflected, "I_a / r^2");
    close(x0.mass, mass, "M");
    close(x0.inertia[(2, 2)], mass + sum_uz2 * reflected, "A_eq,zz");
    close(
        x0.printed_translation[2],
        mass - sum_uz2 * reflected,
        "printed A_eq,zz",
    );
    close(
        x0.damping[(2, 2)],
        sum_uz2 * (coulomb / eps + viscous) / (ratio * ratio),
        "vertical damping",
    );
    close(
        x0.kutta3_limit,
        2.5 * inertia / (coulomb / eps + viscous),
        "RK3 step limit",
    );
    // The time constants are the modes of A_eq^-1 D: D - A_eq / tau is
    // singular for each (its determinant is tiny against det D).
    let det_d = x0.damping.determinant();
    for tau in x0.time_constants {
        let det = (x0.damping - x0.inertia / tau).determinant();
        assert!(
            (det / det_d).abs() < 1e-9,
            "tau = {tau}: det ratio {}",
            det / det_d
        );
    }
    assert!(x0.time_constants.windows(2).all(|w| w[0] <= w[1]));
    // The vertical mode alone (A_eq,zz / D_zz) lies among them.
    let tau_z = x0.inertia[(2, 2)] / x0.damping[(2, 2)];
    assert!(x0.time_constants[0] <= tau_z && tau_z <= x0.time_constants[5]);
    // A ten times sharper friction sign: about ten times faster modes.
    for (slow, fast) in x0.time_constants.iter().zip(&x0.time_constants_sharp) {
        let ratio = slow / fast;
        assert!((9.0..10.01).contains(&ratio), "{ratio}");
    }
}

#[test]
fn significant_digits() {
    assert_eq!(docs::sig(118_518.5, 3), "1.19e5");
    assert_eq!(docs::sig(99_960.0, 3), "1.00e5");
    assert_eq!(docs::sig(0.003_03, 2), "0.0030");
    assert_eq!(docs::sig(1.0e-4, 2), "1.0e-4");
    assert_eq!(docs::sig(161.6, 3), "162");
    assert_eq!(docs::sig(1.3, 2), "1.3");
}
