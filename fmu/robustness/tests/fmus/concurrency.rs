//! Issue #6, concurrency and determinism: traces compared with `same_bits`,
//! every output of both FMUs at every communication point.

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
    let sequential: Vec<Vec<Sample>> = (0..runs)
        .map(|k| {
            let (ps, cs) = variant(&p, &c, k);
            closed_loop(&p, &c, &ps, &cs, H, STEPS)
        })
        .collect();
    for k in 1..runs {
        assert!(
            !same_bits(&sequential[0], &sequential[k]),
            "runs 0 and {k} do not differ"
        );
    }
    // All instances alive at once, interleaved step by step in each thread.
    let parallel: Vec<Vec<Sample>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|th| {
                let (p, c) = (&p, &c);
                s.spawn(move || {
                    let mine: Vec<usize> = (0..runs).filter(|k| k % threads == th).collect();
                    let mut loops: Vec<ClosedLoop> = mine
                        .iter()
                        .map(|&k| {
                            let (ps, cs) = variant(p, c, k);
                            ClosedLoop::new(p, c, &ps, &cs, &format!("run{k}"))
                        })
                        .collect();
                    let mut traces = vec![Vec::new(); loops.len()];
                    for _ in 0..STEPS {
                        for (l, t) in loops.iter_mut().zip(traces.iter_mut()) {
                            t.push(l.step(H));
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
    eprintln!("concurrency: {runs} plant + {runs} controller instances on {threads} threads, {STEPS} steps each: bit-identical");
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
