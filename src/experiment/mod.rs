//! The paper's experiments as data: each returns plain structs that the
//! CLI prints and the lab draws. Timing, files and threads belong to the caller.

pub mod cargo;
pub mod compare;
pub mod fig3;
pub mod fig4;
pub mod paper_numbers;
pub mod quadratic_problems;
pub mod rendezvous;
pub mod robustness;
pub mod stepped;
pub mod table2;
pub mod timing;
