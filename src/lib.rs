//! cafvi-lab: continuous-action fitted value iteration (CAFVI) for
//! control-affine systems, after Faust, Ruymgaart, Salman, Fierro and Tapia,
//! "Continuous Action Reinforcement Learning for Control-Affine Systems with
//! Unknown Dynamics", IEEE/CAA J. Automatica Sinica 1(3), 2014.
//!
//! The core (everything but `app`) is pure: it takes seeded random number
//! generators and returns data; it names no GUI, clock or OS entropy.
//!
//! | paper | module |
//! |---|---|
//! | eq. (12), the axis maximum | [`policy::axis`] |
//! | eq. (13)-(15), Manhattan, Convex Sum, Axial Sum | [`policy::axial`] |
//! | Discrete and HOOT baselines (Sec. 4) | [`policy::grid`] |
//! | HOO (Mansley et al.) | [`policy::hoo`] |
//! | Prop. 3.1, the box-constrained maximum of a known quadratic | [`quadratic`] |
//! | Table 2 | [`experiment::table2`] |
//! | Fig. 3, gain ratios against shape | [`experiment::fig3`] |
//! | Fig. 4, decision time against d_u | [`experiment::fig4`] |
//! | eq. (1), control-affine generative models | [`system`] |
//! | eq. (16) corrected, the quadrotor with a suspended load | [`system::cargo`] |
//! | eq. (6)-(7), quadratic basis, V = theta^T F, Lambda, viability | [`value`] |
//! | eq. (2), tasks: reward, goal set, sampling box; eq. (4) Q = V o D | [`task`] |
//! | Sec. 4.2, the cargo delivery task and Table 3's metrics | [`task::cargo`] |
//! | the planner (closed-loop rollout, 50 Hz, 100 s cap) | [`task::rollout`] |
//! | Algorithm 1, CAFVI, steppable | [`learn`] |
//! | Table 3, Fig. 5, Fig. 6, the Table 4 flight analogue | [`experiment::cargo`] |
//! | Sec. 4.3, N vehicles with loads and M ground robots | [`system::rendezvous`] |
//! | Sec. 4.3, the rendezvous task: features, reward, done rule, starts | [`task::rendezvous`] |
//! | Figs. 8-9, the rendezvous per policy | [`experiment::rendezvous`] |

#[cfg(feature = "gui")]
pub mod app;
pub mod colormap;
pub mod experiment;
pub mod learn;
pub mod policy;
pub mod quadratic;
pub mod system;
pub mod table;
pub mod task;
pub mod value;
