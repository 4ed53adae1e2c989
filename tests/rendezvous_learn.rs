//! The rendezvous experiment (Sec. 4.3, Figs. 8-9): Convex Sum learns a
//! viable theta and the agents meet from SPEC's starts, at a point between
//! the starts and nearer the slower agent; the many-agent case learns and
//! meets too; baselines are skipped where their grids are too large.

use cafvi_lab::experiment::rendezvous::{self as rdv, RendezvousExperimentParams};
use cafvi_lab::policy::PolicyKind;
use cafvi_lab::task::rendezvous::RendezvousWeights;

fn zero_clock() -> f64 {
    0.0
}

fn sized(vehicles: usize, robots: usize) -> RendezvousExperimentParams {
    let mut p = RendezvousExperimentParams::default();
    p.task.model.vehicles = vehicles;
    p.task.model.robots = robots;
    p
}

/// Learns with Convex Sum and plans with it; returns the record.
fn convex_sum(p: &RendezvousExperimentParams, seed: u64) -> rdv::MethodRecord {
    let learned = rdv::learn(p, PolicyKind::ConvexSum, seed, &zero_clock).unwrap();
    assert!(
        learned.outcome.viable,
        "theta {:?} is not viable",
        learned.outcome.theta
    );
    rdv::method(p, PolicyKind::ConvexSum, &learned, seed, &zero_clock).unwrap()
}

#[test]
fn convex_sum_meets_between_the_starts_nearer_the_slower_robot() {
    let p = sized(1, 1);
    let record = convex_sum(&p, 0);
    let m = record.metrics.expect("planned");
    assert!(m.completed, "did not meet: {m:?}");
    assert!(m.t_s < 30.0, "took {} s", m.t_s);
    assert!(m.final_distance_m <= 0.05);
    // Between the starts (-2,-2,1) and (2,2,0), nearer the robot (1 m/s^2 against 3).
    let f = record.toward_robots.unwrap();
    assert!(f > 0.5 && f < 1.0, "fraction toward the robot {f}");
    assert!(
        m.meeting_point_m[2].abs() < 0.05,
        "meets at the robot's height"
    );
}

#[test]
fn a_slower_robot_moves_the_meeting_point_toward_it() {
    // Fig. 9a: the meeting point lies nearer the slower robot. Learn and
    // plan with the robot at 0.5 and at 3 m/s^2 (the vehicle at 3).
    let fraction = |robot_m_s2: f64| {
        let mut p = sized(1, 1);
        p.task.model.robot_input_bound_m_s2 = robot_m_s2;
        let record = convex_sum(&p, 0);
        assert!(record.metrics.as_ref().unwrap().completed);
        record.toward_robots.unwrap()
    };
    let (slow, fast) = (fraction(0.5), fraction(3.0));
    assert!(
        slow > fast + 0.05,
        "toward a 0.5 m/s^2 robot {slow}, a 3 m/s^2 robot {fast}"
    );
}

#[test]
fn several_vehicles_and_robots_learn_and_meet() {
    // d_u = 3 * 3 + 2 * 2 = 13 (the CLI runs 10 and 5, REPRODUCTION.md).
    let mut p = sized(3, 2);
    p.learn.n_s = 500;
    p.learn.max_iterations = 150;
    let record = convex_sum(&p, 0);
    let m = record.metrics.expect("planned");
    assert!(m.completed, "did not meet: {m:?}");
    // Between the starts; with three vehicles pulling on two robots the
    // meeting point is not nearer the robots (REPRODUCTION.md, "Rendezvous").
    let f = record.toward_robots.unwrap();
    assert!(f > 0.0 && f < 1.0, "fraction toward the robots {f}");
}

#[test]
fn grid_baselines_are_skipped_beyond_a_million_samples() {
    let p = sized(1, 1);
    assert_eq!(p.skip_reason(PolicyKind::Discrete), None, "13^5 = 371293");
    assert_eq!(p.skip_reason(PolicyKind::Hoot), None, "3 * 11^5 = 483153");
    let big = sized(2, 1);
    let reason = big.skip_reason(PolicyKind::Discrete).unwrap();
    assert!(reason.contains("d_u = 8"), "{reason}");
    assert!(big.skip_reason(PolicyKind::Hoot).is_some());
    assert_eq!(big.skip_reason(PolicyKind::ConvexSum), None);
    // A skipped policy is reported, not planned.
    let learned = rdv::LearnedTheta {
        policy: PolicyKind::ConvexSum,
        outcome: cafvi_lab::learn::LearnOutcome {
            theta: vec![-1.0; 5],
            viable: true,
            iterations: 1,
            status: cafvi_lab::learn::LearnStatus::Converged,
            curve: vec![],
            residuals: vec![],
            samples: 0,
        },
        learning_time_s: 0.0,
    };
    let r = rdv::method(&big, PolicyKind::Discrete, &learned, 0, &zero_clock).unwrap();
    assert!(r.skipped.is_some() && r.metrics.is_none());
}

#[test]
fn a_non_viable_theta_is_not_planned_with() {
    let p = sized(1, 1);
    let learned = rdv::LearnedTheta {
        policy: PolicyKind::ConvexSum,
        outcome: cafvi_lab::learn::LearnOutcome {
            theta: vec![-1.0, 0.5, -1.0, -1.0, -1.0],
            viable: false,
            iterations: 1,
            status: cafvi_lab::learn::LearnStatus::Converged,
            curve: vec![],
            residuals: vec![],
            samples: 0,
        },
        learning_time_s: 0.0,
    };
    let r = rdv::method(&p, PolicyKind::ConvexSum, &learned, 0, &zero_clock).unwrap();
    assert!(r.skipped.unwrap().contains("not viable"));
    assert!(r.metrics.is_none());
}

#[test]
fn spec_terms_alone_are_a_valid_reward() {
    let mut p = sized(1, 1);
    p.task.reward = RendezvousWeights::spec_terms();
    assert!(p.validate().is_ok());
    p.task.reward.swing = f64::NAN;
    assert!(p.validate().unwrap_err().0.contains("swing"));
}
