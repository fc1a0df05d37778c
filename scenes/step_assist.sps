# Fig. 17 under the paper's protocol (issue 23): the forward-walking user (scenes/step_user.sps)
# wearing the exoskeleton (scenes/step_exo_setup.sps), 60 s, with the method or one of its
# controls (exo_mode 0 method, 1 blind, 2 fixed clock, 3 transparent, 4 oracle). The user's
# torque over t_ss..60 s divided by the same user walking alone with high gains
# (scenes/human_step.sps) is Fig. 17's ratio; tools/assist_step_experiments.sh runs the grid,
# the controls and the alone baselines over initial conditions and writes docs/assist-step.md.
#   stylephase run scenes/step_assist.sps --set user_low=1
import "step_exo_setup.sps"

experiment assist {
  duration = 60 s
  step = 0.5 ms
  record_every = 20 ms
  record = [walker.phase, pg.phase, user_est.phase_pred, exo_cop.phase, pg_style.w, user_est.style, user.base.pos, exo.base.pos,
            user.l_foot.pos, user.l_knee.angle, walker.y[5], user.torque_total, exo.torque_total]
  fall when user.base.height < 0.5 m || exo.base.height < 0.5 m
  metric user_torque = mean(user.torque_total) from t_ss
  metric exo_torque = mean(exo.torque_total) from t_ss
  metric forward = final(user.base.pos[0])
  metric x30 = final(user.base.pos[0]) to t_ss
  metric speed = mean(user.base.linvel[0]) from t_ss
  metric drift = max(abs(user.base.pos[1])) from 10 s
  metric phase_err = rms(wrap(pg.phase - walker.phase)) from t_ss
  metric est_err = rms(wrap(user_est.phase - model_phase_offset - walker.phase)) from t_ss
  metric pred_err = rms(wrap(user_est.phase_pred - model_phase_offset - walker.phase)) from t_ss
  metric t_end = final(user.base.height * 0 + t)
  metric cop_sin = mean(sin(exo_cop.phase - pg.phase)) from t_ss
  metric cop_cos = mean(cos(exo_cop.phase - pg.phase)) from t_ss
  # The report's figures (docs/report.md): the paper's Figs. 13, 14 and 16 for this walk.
  figure fig13_styles {
    title = "Fig. 13: the pattern generator's style (pg_style.w) and the estimated user style (user_est.style)"
    signals = [pg_style.w, user_est.style]
  }
  figure fig14_phases {
    title = "Fig. 14: phases of the user (walker), its predicted estimate (model coordinates), the pattern generator and the exoskeleton's CoP"
    signals = [walker.phase, user_est.phase_pred, pg.phase, exo_cop.phase]
  }
  figure fig14_differences {
    title = "Fig. 14: the pattern generator's phase against the user's"
    signals = [walker.phase, pg.phase]
    differences = true
  }
  figure fig16_knee {
    title = "Fig. 16: the user's left knee and its reference (walker.y[5])"
    signals = [user.l_knee.angle, walker.y[5]]
  }
  figure torques {
    title = "Total |u| of the user and of the exoskeleton (Fig. 17's numerator)"
    signals = [user.torque_total, exo.torque_total]
  }
}
