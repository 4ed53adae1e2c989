//! The planner: rows re-simulate exactly, inputs stay in bounds, and a
//! learned Convex Sum controller reaches the goal set from a fixed start.

use cafvi_lab::experiment::cargo::{self, CargoExperimentParams, StartRule};
use cafvi_lab::policy::PolicyKind;
use cafvi_lab::system::ControlAffine;
use cafvi_lab::task::cargo::{CargoMetrics, CargoTask};
use cafvi_lab::task::rollout::{Rollout, RolloutEnd};
use cafvi_lab::task::Task;

/// A viable theta of the order the learner finds (not learned: the checks
/// below are about the planner, whatever theta it is given).
const THETA: [f64; 4] = [-23.3, -0.6, -150.0, -1.9];

fn short(seconds: f64) -> CargoExperimentParams {
    let mut p = CargoExperimentParams::default();
    p.rollout.max_duration_s = seconds;
    p
}

#[test]
fn planned_rows_resimulate_exactly() {
    let p = short(20.0);
    let task = p.task().unwrap();
    let trajectory = cargo::plan(
        &p,
        PolicyKind::ConvexSum,
        &THETA,
        CargoTask::state_at_rest([-2.0, -2.0, 1.0]),
        0,
    )
    .unwrap();
    assert!(trajectory.rows.len() > 10);
    let mut next = vec![0.0; 10];
    for pair in trajectory.rows.windows(2) {
        let u = pair[0]
            .u
            .as_ref()
            .expect("every row but the last has an input");
        task.system().step(&pair[0].x, u, &mut next);
        assert_eq!(next, pair[1].x, "row at t = {}", pair[0].t_s);
        assert!((pair[1].t_s - pair[0].t_s - 0.02).abs() < 1e-12);
    }
    assert!(trajectory.rows.last().unwrap().u.is_none());
}

#[test]
fn inputs_stay_in_bounds_for_every_policy() {
    let p = short(4.0);
    let task = p.task().unwrap();
    for kind in PolicyKind::ALL {
        let trajectory = cargo::plan(
            &p,
            kind,
            &THETA,
            CargoTask::state_at_rest([2.5, -1.0, 1.5]),
            1,
        )
        .unwrap();
        for row in &trajectory.rows {
            if let Some(u) = &row.u {
                assert!(task.system().input_bounds().contains(u), "{kind}: {u:?}");
            }
        }
        assert!(trajectory
            .rows
            .iter()
            .any(|r| r.u.as_ref().is_some_and(|u| u.iter().any(|v| *v != 0.0))));
    }
}

#[test]
fn steppable_rollout_matches_the_whole_run() {
    let p = short(3.0);
    let start = CargoTask::state_at_rest([1.0, 2.0, 0.5]);
    let whole = cargo::plan(&p, PolicyKind::AxialSum, &THETA, start.clone(), 0).unwrap();
    let mut rollout = Rollout::new(
        p.task().unwrap(),
        p.policy(PolicyKind::AxialSum),
        THETA.to_vec(),
        start,
        p.rollout.clone(),
        0,
    )
    .unwrap();
    let mut steps = 0;
    while rollout.step().is_some() {
        steps += 1;
    }
    assert_eq!(steps + 1, whole.rows.len());
    assert_eq!(rollout.trajectory(), &whole);
    assert_eq!(whole.end, Some(RolloutEnd::TimeCap));
}

#[test]
fn learned_convex_sum_controller_reaches_the_goal_from_a_fixed_start() {
    let mut p = CargoExperimentParams {
        start: StartRule::Fixed([-2.0, -2.0, 1.0]),
        ..Default::default()
    };
    p.learn.n_s = 500;
    let learning = cargo::learn(&p, PolicyKind::ConvexSum, 0).unwrap();
    assert!(learning.viable, "theta {:?}", learning.theta);
    let trajectory = cargo::plan(
        &p,
        PolicyKind::ConvexSum,
        &learning.theta,
        p.start_state(0),
        0,
    )
    .unwrap();
    let m = CargoMetrics::of(&trajectory);
    assert!(m.completed, "{m:?}");
    assert!(p
        .task()
        .unwrap()
        .in_goal(&trajectory.rows.last().unwrap().x));
    assert!(
        m.final_p_m <= 0.010 && m.max_eta_rad.to_degrees() < 20.0,
        "{m:?}"
    );
}
