//! Issues #6 and #18, concurrency and determinism: traces compared with
//! `same_bits`, every output of every FMU of the loop at every communication
//! point.

use fmu_robustness::*;

use crate::common::*;

/// The k-th run's parameters: different start poses and gains, so that the
/// runs differ from each other (a shared global would mix them up).
fn variant(p: &Fmu, c: &Fmu, k: usize) -> (Starts, Starts) {
    let dx = 0.002 * k as f64;
    let plant = vec![(p.vr("pose_start[1]"), p.start("pose_start[1]") + dx)];
    let ctrl = vec![(c.vr("K1[1]"), c.start("K1[1]") * (1.0 + 0.1 * k as f64))];
    (plant, ctrl)
}

const H: f64 = 0.01;
const STEPS: usize = 40;

/// Many instances of each FMU in one process (one loaded library each),
/// stepped from several threads at once: bit-identical to the same runs
/// done one after another.
#[test]
fn parallel_instances_match_sequential_runs_bit_for_bit() {
    let (p, c) = (plant(), controller());
    let runs = env_usize("FMU_CONCURRENT_RUNS", 8);
    let threads = env_usize("FMU_THREADS", 4);
    parallel_matches_sequential(runs, threads, H, STEPS, |k, name| {
        let (ps, cs) = variant(&p, &c, k);
        ClosedLoop::new(&p, &c, &ps, &cs, name)
    });
    eprintln!("concurrency: {runs} plant + {runs} controller instances on {threads} threads, {STEPS} steps each: bit-identical");
}

/// The three-FMU loop of the realistic robot (elastic cables, encoder
/// feedback with stretch compensation, the sensors of presets/sensors.txt),
/// each run with a noise seed and a start pose of its own: the sensors'
/// instances are independent (a generator or delay line shared between
/// instances would mix the runs up), in parallel as one after another.
#[test]
fn parallel_three_fmu_loops_match_sequential_runs_bit_for_bit() {
    const H: f64 = 1e-3;
    let (p, s, c) = (plant(), sensors(), controller());
    let runs = env_usize("FMU_CONCURRENT_RUNS", 8);
    let threads = env_usize("FMU_THREADS", 4);
    parallel_matches_sequential(runs, threads, H, STEPS, |k, name| {
        let (pp, sp, cp) = realistic(&p, &s, &c, 1);
        let (dx, _) = variant(&p, &c, k);
        let pp = pp.and(Params::reals(&dx));
        let seed = Params::named(&s, &[], &[("noise_seed", 100 + k as i32)], &[]);
        ClosedLoop::with((&p, &pp), Some((&s, &sp.and(seed))), (&c, &cp), name)
    });
    eprintln!("concurrency: {runs} three-FMU loops (elastic cables, encoder feedback, sensors on) on {threads} threads, {STEPS} steps each: bit-identical");
}

/// `runs` loops from `make(k, name)`, first one after another, then all
/// alive at once, `threads` threads each stepping its share interleaved:
/// the runs differ from each other and each parallel run has the bits of
/// its sequential twin.
fn parallel_matches_sequential(
    runs: usize,
    threads: usize,
    h: f64,
    steps: usize,
    make: impl Fn(usize, &str) -> ClosedLoop + Sync,
) {
    let sequential: Vec<Vec<Sample>> = (0..runs)
        .map(|k| make(k, &format!("seq{k}")).run(h, steps))
        .collect();
    for k in 1..runs {
        assert!(
            !same_bits(&sequential[0], &sequential[k]),
            "runs 0 and {k} do not differ"
        );
    }
    let make = &make;
    let parallel: Vec<Vec<Sample>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|th| {
                s.spawn(move || {
                    let mine: Vec<usize> = (0..runs).filter(|k| k % threads == th).collect();
                    let mut loops: Vec<ClosedLoop> =
                        mine.iter().map(|&k| make(k, &format!("run{k}"))).collect();
                    let mut traces = vec![Vec::new(); loops.len()];
                    for _ in 0..steps {
                        for (l, t) in loops.iter_mut().zip(traces.iter_mut()) {
                            t.push(l.step(h));
                        }
                    }
                    for (l, t) in loops.iter_mut().zip(traces.iter_mut()) {
                        t.push(l.exchange());
                    }
                    mine.into_iter().zip(traces).collect::<Vec<_>>()
                })
            })
            .collect();
        let mut all: Vec<(usize, Vec<Sample>)> = handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect();
        all.sort_by_key(|(k, _)| *k);
        all.into_iter().map(|(_, t)| t).collect()
    });
    for k in 0..runs {
        assert!(
            same_bits(&sequential[k], &parallel[k]),
            "run {k} differs when run in parallel"
        );
    }
}

/// The same inputs give bit-identical outputs across runs (fresh instances,
/// and a second import of the same archives = a second copy of the library).
#[test]
fn runs_are_bit_identical() {
    let (p, c) = (plant(), controller());
    let a = closed_loop(&p, &c, &Vec::new(), &Vec::new(), H, STEPS);
    let b = closed_loop(&p, &c, &Vec::new(), &Vec::new(), H, STEPS);
    assert!(same_bits(&a, &b));
    let (p2, c2) = (plant(), controller());
    let d = closed_loop(&p2, &c2, &Vec::new(), &Vec::new(), H, STEPS);
    assert!(same_bits(&a, &d));
}

/// Saving, restoring and re-stepping an FMU state reproduces the original
/// run exactly, several times and from several save points.
#[test]
fn save_restore_restep_reproduces_the_run() {
    let (p, c) = (plant(), controller());
    let reference = closed_loop(&p, &c, &Vec::new(), &Vec::new(), H, STEPS);
    let mut lp = ClosedLoop::new(&p, &c, &Vec::new(), &Vec::new(), "restore");
    let mut trace = Vec::new();
    for k in 0..STEPS {
        if k == 10 || k == 25 {
            let sp = lp.plant.get_fmu_state().unwrap();
            let sc = lp.ctrl.get_fmu_state().unwrap();
            let t = lp.time;
            // Wander off with different inputs, then come back.
            for _ in 0..5 {
                lp.exchange();
                let tq = vec![1.0; 8];
                fmi::fmi2::instance::Common::set_real(
                    &mut lp.plant,
                    &lp.vrs.plant_torque.clone(),
                    &tq,
                )
                .unwrap();
                fmi::fmi2::instance::CoSimulation::do_step(&lp.plant, lp.time, H, true).unwrap();
                fmi::fmi2::instance::CoSimulation::do_step(&lp.ctrl, lp.time, H, true).unwrap();
                lp.time += H;
            }
            let _ = lp.plant.set_fmu_state(&sp);
            let _ = lp.ctrl.set_fmu_state(&sc);
            lp.time = t;
        }
        trace.push(lp.step(H));
    }
    trace.push(lp.exchange());
    assert!(same_bits(&reference, &trace), "restored run differs");
}
