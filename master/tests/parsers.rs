//! Unit tests of the FMU-independent logic: connection lists, array expansion,
//! presets, loop detection, values, CSV and statistics.

use std::collections::BTreeMap;

use cogiro_cosim::engine::connections::{array_elements, split_index};
use cogiro_cosim::engine::schedule::{schedule, Feedthrough, Link};
use cogiro_cosim::{
    cogiro, expand_connections, format_f64, parse_assignment, parse_connections, ColumnStats,
    Connection, Error, Preset, Recorder, Value, VarKind, VarRef,
};

fn names(prefix: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{prefix}[{i}]")).collect()
}

fn cogiro_vars() -> BTreeMap<String, Vec<String>> {
    let mut plant = names("pose", 6);
    plant.extend(names("velocity", 6));
    plant.extend(names("torque", 8));
    plant.extend(names("tension", 8));
    plant.extend(names("winch_angle", 8));
    plant.extend(names("winch_speed", 8));
    plant.push("slack_cables".into());
    let mut ctrl = names("pose", 6);
    ctrl.extend(names("velocity", 6));
    ctrl.extend(names("winch_angle", 8));
    ctrl.extend(names("winch_speed", 8));
    ctrl.extend(names("torque", 8));
    ctrl.extend(names("chi_hat", 34));
    BTreeMap::from([("plant".to_owned(), plant), ("controller".to_owned(), ctrl)])
}

#[test]
fn parses_lines_comments_and_blank_lines() {
    let text = "# header\n\nplant.pose[1] -> controller.pose[1]  # trailing\n  a.b.c->d.e\n";
    let c = parse_connections(text, "f.txt").unwrap();
    assert_eq!(c.len(), 2);
    assert_eq!(c[0].from, VarRef::new("plant", "pose[1]"));
    assert_eq!(c[0].to, VarRef::new("controller", "pose[1]"));
    assert_eq!(c[1].from, VarRef::new("a", "b.c"));
    assert_eq!(c[0].to_string(), "plant.pose[1] -> controller.pose[1]");
}

#[test]
fn connection_parse_errors_have_line_numbers() {
    for (text, line) in [
        ("a.b -> c.d\nnot a connection\n", 2),
        ("\n\nplant -> controller.pose\n", 3),
        ("a.b -> c.d -> e.f", 1),
        ("a.b ->", 1),
    ] {
        match parse_connections(text, "conn.txt") {
            Err(Error::Parse { file, line: l, .. }) => {
                assert_eq!(file, "conn.txt");
                assert_eq!(l, line, "{text:?}");
            }
            other => panic!("{text:?}: {other:?}"),
        }
    }
}

#[test]
fn builtin_cogiro_loops_expand_to_20_and_24_connections() {
    // Pose feedback: pose, velocity to the controller, torque back.
    let c = expand_connections(&cogiro::connections(), &cogiro_vars()).unwrap();
    assert_eq!(c.len(), 6 + 6 + 8);
    assert_eq!(c[0].to_string(), "plant.pose[1] -> controller.pose[1]");
    assert_eq!(
        c[11].to_string(),
        "plant.velocity[6] -> controller.velocity[6]"
    );
    assert_eq!(c[19].to_string(), "controller.torque[8] -> plant.torque[8]");
    assert!(c.iter().all(|c| !c.from.var.starts_with("winch")), "{c:?}");
    // Encoder feedback: winch angles and speeds to the controller, no pose.
    let c = expand_connections(&cogiro::encoder_connections(), &cogiro_vars()).unwrap();
    assert_eq!(c.len(), 8 + 8 + 8);
    assert_eq!(
        c[0].to_string(),
        "plant.winch_angle[1] -> controller.winch_angle[1]"
    );
    assert_eq!(
        c[15].to_string(),
        "plant.winch_speed[8] -> controller.winch_speed[8]"
    );
    assert_eq!(c[23].to_string(), "controller.torque[8] -> plant.torque[8]");
    assert!(c
        .iter()
        .all(|c| c.from.var != "pose" && !c.from.var.starts_with("pose[")));
}

#[test]
fn array_expansion_sorts_numerically_and_checks_sizes() {
    let mut vars = BTreeMap::new();
    // Declared out of order, 10 after 9 numerically.
    let mut a: Vec<String> = (1..=10).rev().map(|i| format!("x[{i}]")).collect();
    a.push("x_other".into());
    vars.insert("a".to_owned(), a);
    vars.insert("b".to_owned(), names("y", 10));
    vars.insert("c".to_owned(), names("y", 3));
    let c = expand_connections(
        &[Connection::new(
            VarRef::new("a", "x"),
            VarRef::new("b", "y"),
        )],
        &vars,
    )
    .unwrap();
    assert_eq!(c.len(), 10);
    assert_eq!(c[1].from.var, "x[2]");
    assert_eq!(c[9].from.var, "x[10]");
    assert_eq!(c[9].to.var, "y[10]");

    let e = expand_connections(
        &[Connection::new(
            VarRef::new("a", "x"),
            VarRef::new("c", "y"),
        )],
        &vars,
    );
    assert!(matches!(
        e,
        Err(Error::ArraySizeMismatch {
            n_from: 10,
            n_to: 3,
            ..
        })
    ));
    let e = expand_connections(
        &[Connection::new(
            VarRef::new("a", "z"),
            VarRef::new("c", "y"),
        )],
        &vars,
    );
    assert!(matches!(e, Err(Error::UnknownVariable { ref var, .. }) if var == "z"));
    let e = expand_connections(
        &[Connection::new(
            VarRef::new("q", "x"),
            VarRef::new("c", "y"),
        )],
        &vars,
    );
    assert!(e
        .unwrap_err()
        .to_string()
        .contains("unknown FMU instance 'q'"));

    assert_eq!(
        split_index("base_point[1,2]"),
        Some(("base_point", vec![1, 2]))
    );
    assert_eq!(split_index("pose"), None);
    let two_d = vec![
        "m[2,1]".to_owned(),
        "m[1,2]".to_owned(),
        "m[1,1]".to_owned(),
    ];
    assert_eq!(array_elements(&two_d, "m"), ["m[1,1]", "m[1,2]", "m[2,1]"]);
}

#[test]
fn preset_parser() {
    let p = Preset::parse(
        "# tuned gains\nK1[3] = 250\n\nadapt = true   # comment\n  mode=2\nlam = [1, 2, 3]\n",
        "tuned.txt",
    )
    .unwrap();
    let got: Vec<(&str, &str, usize)> = p
        .entries
        .iter()
        .map(|e| (e.name.as_str(), e.value.as_str(), e.line))
        .collect();
    assert_eq!(
        got,
        [
            ("K1[3]", "250", 2),
            ("adapt", "true", 4),
            ("mode", "2", 5),
            ("lam", "[1, 2, 3]", 6)
        ]
    );
    for (text, line) in [
        ("a = 1\nb 2\n", 2),
        ("= 3", 1),
        ("\n\n\nx =  # nothing\n", 4),
    ] {
        match Preset::parse(text, "bad.txt") {
            Err(Error::Parse { file, line: l, msg }) => {
                assert_eq!((file.as_str(), l), ("bad.txt", line), "{msg}");
            }
            other => panic!("{text:?}: {other:?}"),
        }
    }
    let e = Preset::parse("a = 1\nb 2", "bad.txt")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("bad.txt:2:"), "{e}");
}

#[test]
fn set_assignments() {
    let (r, v) = parse_assignment("controller.K1[3]=250").unwrap();
    assert_eq!(
        (r.instance.as_str(), r.var.as_str(), v.as_str()),
        ("controller", "K1[3]", "250")
    );
    assert!(parse_assignment("K1=3").is_err());
    assert!(parse_assignment("c.K1=").is_err());
    assert!(parse_assignment("c.K1").is_err());
}

#[test]
fn values_parse_with_declared_type() {
    assert_eq!(
        Value::parse_as(VarKind::Real, " 2.5e-3 "),
        Ok(Value::Real(2.5e-3))
    );
    assert_eq!(
        Value::parse_as(VarKind::Integer, "-4"),
        Ok(Value::Integer(-4))
    );
    assert!(Value::parse_as(VarKind::Integer, "4.5").is_err());
    assert_eq!(
        Value::parse_as(VarKind::Boolean, "true"),
        Ok(Value::Boolean(true))
    );
    assert_eq!(
        Value::parse_as(VarKind::Boolean, "0"),
        Ok(Value::Boolean(false))
    );
    assert!(Value::parse_as(VarKind::Boolean, "yes").is_err());
    assert_eq!(
        Value::Integer(3).coerce(VarKind::Real),
        Ok(Value::Real(3.0))
    );
    assert_eq!(
        Value::Real(3.0).coerce(VarKind::Integer),
        Ok(Value::Integer(3))
    );
    assert!(Value::Real(3.5).coerce(VarKind::Integer).is_err());
    assert!(Value::Boolean(true).coerce(VarKind::Real).is_err());
}

fn link(from: &str, to: &str, ft: Feedthrough) -> Link {
    Link {
        from: VarRef::parse(from).unwrap(),
        to: VarRef::parse(to).unwrap(),
        feedthrough: ft,
    }
}

#[test]
fn schedule_orders_feedthrough_after_its_inputs() {
    let links = vec![
        // Declared in the "wrong" order on purpose.
        link(
            "controller.torque[1]",
            "plant.torque[1]",
            Feedthrough::Inputs(vec!["pose[1]".into()]),
        ),
        link("plant.pose[1]", "controller.pose[1]", Feedthrough::None),
        link(
            "plant.tension[1]",
            "logger.tension[1]",
            Feedthrough::Inputs(vec!["torque[1]".into()]),
        ),
    ];
    let levels = schedule(&links).unwrap();
    assert_eq!(levels, vec![vec![1], vec![0], vec![2]]);
    assert!(schedule(&[]).unwrap().is_empty());
}

#[test]
fn schedule_detects_algebraic_loops() {
    let links = vec![
        link(
            "plant.tension[1]",
            "controller.pose[1]",
            Feedthrough::Inputs(vec!["torque[1]".into()]),
        ),
        link("controller.torque[1]", "plant.torque[1]", Feedthrough::All),
    ];
    match schedule(&links) {
        Err(Error::AlgebraicLoop { cycle }) => {
            assert_eq!(cycle.first(), cycle.last());
            assert_eq!(cycle.len(), 5, "{cycle:?}");
            for v in [
                "plant.tension[1]",
                "controller.pose[1]",
                "controller.torque[1]",
                "plant.torque[1]",
            ] {
                assert!(cycle.iter().any(|c| c == v), "{cycle:?}");
            }
        }
        other => panic!("{other:?}"),
    }
    // Self loop through one FMU.
    let self_loop = vec![link("a.y", "a.u", Feedthrough::Inputs(vec!["u".into()]))];
    assert!(matches!(
        schedule(&self_loop),
        Err(Error::AlgebraicLoop { .. })
    ));
    // Feedthrough from an input that is not in the loop: fine.
    let ok = vec![
        link(
            "plant.tension[1]",
            "controller.pose[1]",
            Feedthrough::Inputs(vec!["wrench".into()]),
        ),
        link("controller.torque[1]", "plant.torque[1]", Feedthrough::All),
    ];
    assert_eq!(schedule(&ok).unwrap(), vec![vec![0], vec![1]]);
}

#[test]
fn recorder_csv_round_trips_and_quotes() {
    let mut r = Recorder::new(["plant.pose[1]".to_owned(), "m.base_point[1,2]".to_owned()]);
    let rows = [
        [0.0, 0.1, -1e-300],
        [1e-3, 1.0 / 3.0, 123456789.125],
        [2e-3, f64::MAX, 5e-6],
    ];
    for row in &rows {
        r.push_row(row);
    }
    assert_eq!(r.len(), 3);
    let mut buf = Vec::new();
    r.write_csv(&mut buf).unwrap();
    let text = String::from_utf8(buf).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time,plant.pose[1],\"m.base_point[1,2]\""
    );
    for row in &rows {
        let parsed: Vec<f64> = lines
            .next()
            .unwrap()
            .split(',')
            .map(|s| s.parse().unwrap())
            .collect();
        assert_eq!(&parsed[..], &row[..]);
    }
    assert_eq!(format_f64(0.1), "0.1");
    assert_eq!(format_f64(1e-7), "1e-7");
    assert_eq!(format_f64(-2.5), "-2.5");
    assert_eq!(
        r.column("plant.pose[1]").unwrap(),
        vec![0.1, 1.0 / 3.0, f64::MAX]
    );
    assert_eq!(r.time(), vec![0.0, 1e-3, 2e-3]);
    assert!(r.column("nope").is_none());
}

#[test]
fn column_statistics() {
    let s = ColumnStats::of([1.0, -3.0, f64::NAN, 2.0]).unwrap();
    assert_eq!((s.min, s.max, s.max_abs), (-3.0, 2.0, 3.0));
    assert_eq!(s.mean, 0.0);
    assert!((s.rms - (14.0f64 / 3.0).sqrt()).abs() < 1e-15);
    assert_eq!((s.first, s.non_finite, s.count), (1.0, 1, 4));
    assert_eq!(s.last, 2.0);
    assert!(ColumnStats::of([]).is_none());
}
