//! The default CoGiRo loop on the real FMUs (`build/fmus`, required).

mod common;

use cogiro_cosim::{cogiro, System};

#[test]
fn default_loop_half_second_at_1ms() {
    let (plant, controller) = common::require_cogiro_fmus();
    let mut sys = System::new();
    sys.add_fmu("plant", &plant).unwrap();
    sys.add_fmu("controller", &controller).unwrap();
    sys.add_connections(&cogiro::connections()).unwrap();
    assert_eq!(sys.connections().len(), 36);
    let levels = sys.exchange_levels().unwrap();
    assert!(
        levels[0].iter().all(|c| c.from.instance == "plant"),
        "{levels:?}"
    );
    sys.run(0.5, 1e-3, |_, _| Ok(())).unwrap();
    let rec = sys.recorder();
    assert_eq!(rec.len(), 501);
    for (k, row) in rec.rows().enumerate() {
        for (j, v) in row.iter().enumerate() {
            assert!(v.is_finite(), "row {k}: {} = {v}", rec.columns()[j]);
        }
    }
    for i in 1..=6 {
        let p = rec.column(&format!("plant.pose[{i}]")).unwrap();
        let drift = p.iter().map(|x| (x - p[0]).abs()).fold(0.0, f64::max);
        // Near its start: position components within 5 cm / 0.05 rad in 0.5 s.
        assert!(drift < 0.05, "plant.pose[{i}] moved {drift} from {}", p[0]);
    }
    sys.terminate().unwrap();
}
