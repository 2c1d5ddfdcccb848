//! The one-declaration interface: start values from the defaults, the
//! mappings both ways, the dependencies in the table and the XML, and the
//! mistakes a declaration can make reported by `validate`.

use fmi2_export::{
    model_description, Access, BaseUnit, Causality::*, Declaration, Dep, Emit, Interface,
    ModelInfo, Start, UnitDefinition, Values, Var, Variability::*, Written,
};

#[derive(Clone, Debug, PartialEq)]
struct Config {
    k: f64,
    gains: [f64; 3],
    enabled: bool,
    mode: i32,
    /// Shown with the other sign.
    depth: f64,
}

#[derive(Clone, Debug, PartialEq)]
struct Inputs {
    u: [f64; 2],
}

struct Model {
    y: [f64; 2],
    s: f64,
    sum: f64,
}

fn defaults() -> Config {
    Config {
        k: 4.0,
        gains: [1.0, 2.0, 3.0],
        enabled: true,
        mode: 2,
        depth: 9.5,
    }
}

fn declare() -> Interface<Config, Inputs, Model> {
    let mut d = Declaration::new(defaults(), Inputs { u: [0.5, -0.5] });
    d.input(
        Var::real("u", Input, Continuous).unit("N").array(2),
        Access::reals(|i: &mut Inputs| &mut i.u[..]),
    );
    d.parameter(
        Var::real("k", Parameter, Fixed).unit("N"),
        Access::real(|c: &mut Config| &mut c.k),
    );
    d.parameter(
        Var::real("gain", Parameter, Tunable).array(3),
        Access::reals(|c: &mut Config| &mut c.gains[..]),
    );
    d.parameter(
        Var::boolean("enabled", Parameter, Fixed),
        Access::boolean(|c: &mut Config| &mut c.enabled),
    );
    d.parameter(
        Var::integer("mode", Parameter, Fixed),
        Access::integer(|c: &mut Config| &mut c.mode),
    );
    d.parameter(
        Var::real("height", Parameter, Fixed).unit("N"),
        Access::converted(
            |c: &Config| vec![-c.depth],
            |c: &mut Config, v: &[f64]| c.depth = -v[0],
        ),
    );
    d.emitted(
        Var::real("y", Output, Continuous).unit("N").array(2),
        Emit::reals(|m: &Model| &m.y[..]),
        &[Dep::Same("u"), Dep::All("k")],
    );
    d.emitted(
        Var::real("s", Output, Continuous).unit("N"),
        Emit::real(|m: &Model| m.s),
        &[Dep::All("height")],
    );
    d.emitted(
        Var::real("sum", CalculatedParameter, Fixed),
        Emit::real(|m: &Model| m.sum),
        &[Dep::All("gain")],
    );
    d.finish()
}

#[test]
fn start_values_come_from_the_defaults() {
    let i = declare();
    let t = i.table();
    t.validate().unwrap();
    let start = |name: &str| t.by_name(name).unwrap().start;
    assert_eq!(start("u[2]"), Some(Start::Real(-0.5)));
    assert_eq!(start("k"), Some(Start::Real(4.0)));
    assert_eq!(start("gain[3]"), Some(Start::Real(3.0)));
    assert_eq!(start("enabled"), Some(Start::Boolean(true)));
    assert_eq!(start("mode"), Some(Start::Integer(2)));
    assert_eq!(start("height"), Some(Start::Real(-9.5)));
    // Value references in declaration order.
    let names: Vec<&str> = t.variables().iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "u[1]", "u[2]", "k", "gain[1]", "gain[2]", "gain[3]", "enabled", "mode", "height",
            "y[1]", "y[2]", "s", "sum"
        ]
    );
    assert_eq!(i.range("gain").unwrap().start, 3);
}

#[test]
fn parameters_and_inputs_are_read_and_outputs_written() {
    let i = declare();
    let mut values = Values::from_table(i.table());
    assert_eq!(i.parameters(&values), defaults());
    values.set_real(2, 7.0);
    values.set_reals(3, &[10.0, 20.0, 30.0]);
    values.set_boolean(6, false);
    values.set_integer(7, -3);
    values.set_real(8, 1.25);
    values.set_reals(0, &[3.0, 4.0]);
    assert_eq!(
        i.parameters(&values),
        Config {
            k: 7.0,
            gains: [10.0, 20.0, 30.0],
            enabled: false,
            mode: -3,
            depth: -1.25
        }
    );
    assert_eq!(i.inputs(&values), Inputs { u: [3.0, 4.0] });
    let m = Model {
        y: [5.0, 6.0],
        s: 7.0,
        sum: 8.0,
    };
    i.write(Written::StateOutputs, &m, &mut values);
    assert_eq!(
        (values.reals(9, 2), values.real(11), values.real(12)),
        (&[0.0, 0.0][..], 7.0, 0.0)
    );
    i.write(Written::FeedthroughOutputs, &m, &mut values);
    assert_eq!(values.reals(9, 2), &[5.0, 6.0]);
    i.write(Written::CalculatedParameters, &m, &mut values);
    assert_eq!(values.real(12), 8.0);
}

#[test]
fn dependencies_reach_the_table_and_the_xml() {
    let i = declare();
    let t = i.table();
    let y2 = t.by_name("y[2]").unwrap();
    assert_eq!(y2.depends_on.as_deref(), Some(&[1][..]));
    assert_eq!(y2.initial_depends_on.as_deref(), Some(&[1, 2][..]));
    let s = t.by_name("s").unwrap();
    assert!(s.is_state_output());
    assert_eq!(s.initial_depends_on.as_deref(), Some(&[8][..]));
    let info = ModelInfo {
        model_identifier: "declared",
        model_name: "declared".into(),
        guid: "{0}".into(),
        description: String::new(),
        author: String::new(),
        version: String::new(),
        copyright: None,
        license: None,
        generation_tool: "test".into(),
        generation_date_and_time: "2026-01-01T00:00:00Z".into(),
        default_experiment: None,
        unit_definitions: vec![UnitDefinition::new(
            "N",
            BaseUnit {
                kg: 1,
                m: 1,
                s: -2,
                ..BaseUnit::default()
            },
        )],
    };
    let xml = model_description(&info, t);
    let initial = &xml[xml.find("<InitialUnknowns>").unwrap()..];
    // 1-based indices: y[2] is 11 and depends on u[2] (2) and k (3).
    assert!(
        initial.contains(
            r#"<Unknown index="11" dependencies="2 3" dependenciesKind="dependent dependent"/>"#
        ),
        "{initial}"
    );
    assert!(
        initial.contains(r#"<Unknown index="12" dependencies="9" dependenciesKind="dependent"/>"#),
        "{initial}"
    );
    assert!(
        initial.contains(r#"<Unknown index="13" dependencies="4 5 6" "#),
        "{initial}"
    );
}

#[test]
fn mistakes_are_reported_by_validate() {
    let mut d = Declaration::<Config, Inputs, Model>::new(defaults(), Inputs { u: [0.0; 2] });
    // Four declared, three bound.
    d.parameter(
        Var::real("gain", Parameter, Fixed).array(4),
        Access::reals(|c: &mut Config| &mut c.gains[..]),
    );
    // An input bound as a parameter.
    d.parameter(
        Var::real("x", Input, Continuous),
        Access::real(|c: &mut Config| &mut c.k),
    );
    // A Boolean bound as a Real.
    d.parameter(
        Var::boolean("flag", Parameter, Fixed),
        Access::real(|c: &mut Config| &mut c.depth),
    );
    d.emitted(
        Var::real("y", Output, Continuous),
        Emit::real(|m: &Model| m.s),
        &[Dep::All("nothing")],
    );
    d.emitted(
        Var::real("z", Output, Continuous).array(2),
        Emit::reals(|m: &Model| &m.y[..]),
        &[Dep::Same("gain")],
    );
    let errors = d.finish().table().validate().unwrap_err();
    for needle in [
        "gain: 4 variables declared, 3 values bound",
        "x: causality input does not match its binding",
        "flag: Boolean bound as Real",
        "y: depends on nothing, which is not declared",
        "z[1]: Same(gain) needs gain to have one element per element",
    ] {
        assert!(errors.contains(needle), "{needle} not in:\n{errors}");
    }
}
