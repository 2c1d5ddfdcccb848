//! The variable table builder and its validation.

use fmi2_export::{
    Causality::*, Initial, Start, Values, Var, VarType, Variability::*, VariableTable,
};

#[test]
fn arrays_and_matrices_get_structured_names_and_consecutive_vrs() {
    let mut t = VariableTable::new();
    let torque = t.add_real_array(
        Var::real("torque", Input, Continuous).unit("N.m"),
        &[1.0, 2.0, 3.0],
    );
    let bp = t.add_real_matrix(
        Var::real("base_point", Parameter, Fixed).unit("m"),
        2,
        3,
        &[1., 2., 3., 4., 5., 6.],
    );
    let flags = t.add_array(Var::boolean("on", Parameter, Tunable).start(true), 2);
    let out = t.add_array(Var::real("y", Output, Continuous).depends_on(torque), 2);
    t.validate().unwrap();
    assert_eq!((torque.start, torque.len()), (0, 3));
    assert_eq!((bp.start, bp.len(), bp.cols), (3, 6, 3));
    assert_eq!(bp.at(1, 0), 6);
    let names: Vec<&str> = t.variables().iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "torque[1]",
            "torque[2]",
            "torque[3]",
            "base_point[1,1]",
            "base_point[1,2]",
            "base_point[1,3]",
            "base_point[2,1]",
            "base_point[2,2]",
            "base_point[2,3]",
            "on[1]",
            "on[2]",
            "y[1]",
            "y[2]"
        ]
    );
    assert_eq!(
        t.by_name("base_point[2,3]").unwrap().start,
        Some(Start::Real(6.0))
    );
    assert_eq!(t.get(out.vr(1)).unwrap().depends_on, Some(vec![0, 1, 2]));
    let mut v = Values::from_table(&t);
    assert_eq!(v.reals(torque.start, 3), &[1.0, 2.0, 3.0]);
    assert_eq!(v.array(bp)[4], 5.0);
    assert!(v.boolean(flags.vr(1)));
    v.set_reals(out.start, &[7.0, 8.0]);
    assert_eq!(v.real(out.vr(1)), 8.0);
    v.array_mut(torque)[0] = -1.0;
    assert_eq!(v.try_real(0), Some(-1.0));
    assert_eq!(v.try_real(flags.start), None);
    assert_eq!(t.get(flags.start).unwrap().ty, VarType::Boolean);
}

#[test]
#[should_panic(expected = "accessed as Real")]
fn reals_across_types_panics() {
    let mut t = VariableTable::new();
    t.add(Var::real("a", Input, Continuous).start(0.0));
    t.add(Var::integer("b", Input, Discrete).start(0));
    let v = Values::from_table(&t);
    let _ = v.reals(0, 2);
}

type Build = Box<dyn FnOnce(&mut VariableTable)>;

fn error_of(build: impl FnOnce(&mut VariableTable)) -> String {
    let mut t = VariableTable::new();
    build(&mut t);
    t.validate().expect_err("must be invalid")
}

#[test]
fn validation_catches_fmi_rule_violations() {
    let cases: Vec<(&str, Build)> = vec![
        (
            "duplicate name",
            Box::new(|t| {
                t.add(Var::real("a", Input, Continuous).start(0.0));
                t.add(Var::real("a", Input, Continuous).start(0.0));
            }),
        ),
        (
            "is not allowed by FMI 2.0",
            Box::new(|t| {
                t.add(Var::real("p", Parameter, Continuous).start(0.0));
            }),
        ),
        (
            "initial calculated is not allowed",
            Box::new(|t| {
                t.add(Var::real("p", Parameter, Fixed).initial(Initial::Calculated));
            }),
        ),
        (
            "needs a start value",
            Box::new(|t| {
                t.add(Var::real("u", Input, Continuous));
            }),
        ),
        (
            "must not have a start value",
            Box::new(|t| {
                t.add(
                    Var::real("y", Output, Continuous)
                        .start(1.0)
                        .no_feedthrough(),
                );
            }),
        ),
        (
            "only Real variables can be continuous",
            Box::new(|t| {
                t.add(Var::integer("i", Input, Continuous).start(0));
            }),
        ),
        (
            "start value is Boolean but the variable is Real",
            Box::new(|t| {
                t.add(Var::real("u", Input, Continuous).start(true));
            }),
        ),
        (
            "must declare its direct dependencies",
            Box::new(|t| {
                t.add(Var::real("y", Output, Continuous));
            }),
        ),
        (
            "which is not an input",
            Box::new(|t| {
                let p = t.add(Var::real("p", Parameter, Fixed).start(1.0));
                t.add(Var::real("y", Output, Continuous).depends_on([p]));
            }),
        ),
        (
            "unknown value reference 42",
            Box::new(|t| {
                t.add(Var::real("y", Output, Continuous).depends_on([42]));
            }),
        ),
        (
            "outside [min, max]",
            Box::new(|t| {
                t.add(Var::real("p", Parameter, Fixed).start(-1.0).min(0.0));
            }),
        ),
        (
            "3 start values given for a 2x2 matrix",
            Box::new(|t| {
                t.add_real_matrix(Var::real("m", Parameter, Fixed), 2, 2, &[1.0, 2.0, 3.0]);
            }),
        ),
        (
            "depends_on is only for outputs",
            Box::new(|t| {
                t.add(
                    Var::real("u", Input, Continuous)
                        .start(0.0)
                        .no_feedthrough(),
                );
            }),
        ),
    ];
    for (needle, build) in cases {
        let e = error_of(build);
        assert!(e.contains(needle), "expected '{needle}' in: {e}");
    }
}

#[test]
fn legal_combinations_pass() {
    let mut t = VariableTable::new();
    t.add(Var::real("time", Independent, Continuous));
    t.add(Var::real("c", Output, Constant).start(1.0).no_feedthrough());
    t.add(
        Var::real("cp", CalculatedParameter, Tunable)
            .initial(Initial::Approx)
            .start(1.0),
    );
    t.add(Var::real("l", Local, Continuous));
    t.add(
        Var::real("ye", Output, Continuous)
            .initial(Initial::Exact)
            .start(0.0)
            .no_feedthrough(),
    );
    t.add(Var::integer("n", Input, Discrete).start(3));
    t.validate().unwrap();
    assert_eq!(t.variables()[0].effective_initial(), None);
    assert_eq!(
        t.variables()[3].effective_initial(),
        Some(Initial::Calculated)
    );
}
