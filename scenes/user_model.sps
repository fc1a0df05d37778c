# The learned pattern model of the simulated user's walks, as the exoskeleton's estimator and
# pattern generator use it (scenes/exo_setup.sps): a stacked model of the walker's targets
# (walker.pattern) and the user's measured joint angles (user.joints.angle) over the training
# walks (tools/human_experiments.sh learns it), and the two phase offsets measured by
# scenes/assist_calibrate.sps: the model's phase origin against the user's walker phase, and the
# exoskeleton's CoP phase against its pattern generator's phase.
param model_file = "models/human26_stacked.model"
param model_targets = "walker.pattern"
param model_angles = "user.joints.angle"
param model_phase_offset = 2.103 rad
param exo_cop_offset = -1.466 rad
