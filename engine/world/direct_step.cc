#include "engine/world/direct_step.h"

namespace sp::world {

bool DirectStepper::applies(const btMultiBodyDynamicsWorld& world) {
  if (world.getNumCollisionObjects() != 0 || world.getNumConstraints() != 0 || world.getNumMultiBodyConstraints() != 0)
    return false;
  for (int i = 0; i < world.getNumMultibodies(); ++i) {
    const btMultiBody& mb = *world.getMultiBody(i);
    if (mb.isUsingRK4Integration() || mb.internalNeedsJointFeedback() || mb.getBaseCollider()) return false;
    for (int l = 0; l < mb.getNumLinks(); ++l)
      if (mb.getLink(l).m_collider) return false;
  }
  return true;
}

// What btDiscreteDynamicsWorld::stepSimulation(dt, 0, dt) runs, per multibody, in Bullet 3.24
// with BT_USE_VIRTUAL_CLEARFORCES_AND_GRAVITY (btMultiBodyDynamicsWorld.h defines it):
//   applyGravity                  -> gravity forces, added after the user's forces  [kept]
//   predictUnconstraintMotion     -> interpolation transforms of colliders          [none]
//   collision detection, islands  -> no collision objects                           [none]
//   solveExternalForces           -> forwardKinematics (cached link transforms: not read
//                                    by the dynamics), clearConstraintForces, the
//                                    articulated-body pass with dt                  [kept]
//   island solve, allSolved       -> no contacts or constraints                     [none]
//   solveInternalConstraints      -> processDeltaVeeMultiDof2 (adds the zero constraint
//                                    velocity change and clamps every speed)        [kept]
//   integrateMultiBodyTransforms  -> stepPositionsMultiDof; collider transforms      [kept; none]
//   updateActivationState         -> checkMotionAndSleepIfRequired                  [kept]
//   synchronizeMotionStates       -> rigid bodies only                              [none]
//   clearForces                   -> clearForcesAndTorques                          [kept]
void DirectStepper::step(const btMultiBodyDynamicsWorld& world, btMultiBody& mb, double dt) {
  const btVector3 gravity = world.getGravity();
  const btContactSolverInfo& info = world.getSolverInfo();
  mb.addBaseForce(gravity * mb.getBaseMass());
  // addLinkForce(j, gravity * getLinkMass(j)), inline (Bullet's out-of-line calls cost more
  // than the additions)
  for (int j = 0; j < mb.getNumLinks(); ++j) {
    btMultibodyLink& link = mb.getLink(j);
    link.m_appliedForce += gravity * link.m_mass;
  }
  mb.clearConstraintForces();
  mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(dt, scratch_r_, scratch_v_, scratch_m_, false,
                                                          info.m_jointFeedbackInWorldSpace,
                                                          info.m_jointFeedbackInJointFrame);
  mb.processDeltaVeeMultiDof2();
  mb.stepPositionsMultiDof(dt);
  mb.checkMotionAndSleepIfRequired(dt);
  mb.clearForcesAndTorques();
}

}  // namespace sp::world
