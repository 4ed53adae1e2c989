//! The list of panels: the one place a new panel is registered.

use super::cargo_panel::CargoPanel;
use super::learned_theta::SharedTheta;
use super::learner::LearnerPanel;
use super::paper::PaperPanel;
use super::policies::PoliciesPanel;
use super::rendezvous_panel::RendezvousPanel;
use super::reproduce_panel::ReproducePanel;
use super::robustness_panel::RobustnessPanel;
use super::scaling::ScalingPanel;
use super::Panel;

/// Every panel of the lab, in tab order; the first is the default. To add a
/// panel, add one line here (see the module docs of [`crate::app`]).
pub fn panels() -> Vec<Box<dyn Panel>> {
    // The Learner panel hands its theta to the Cargo delivery panel.
    let learned = SharedTheta::default();
    vec![
        Box::new(PaperPanel::default()),
        Box::new(PoliciesPanel::default()),
        Box::new(ScalingPanel::default()),
        Box::new(LearnerPanel::new(learned.clone())),
        Box::new(CargoPanel::new(learned)),
        Box::new(RendezvousPanel::default()),
        Box::new(RobustnessPanel::default()),
        Box::new(ReproducePanel::default()),
    ]
}
