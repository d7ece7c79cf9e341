#include "sim/runner/step_trace.hpp"

namespace leash::sim {

StepTrace::StepTrace(std::ostream& out) : out_(out) {
  out_ << "time_s,round,safety_stop,x_m,y_m,heading_rad,teacher_heading_rad,turn_axis,interaction,obstacle_ahead,gripper,"
          "raw_winner,raw_activity,winner,winner_activity,desired_orientation_rad,context_best,"
          "context_best_activity,context_recognised,context_active,context_recruited,inhibited_in_active,"
          "wrong_winner,new_correction,vigilance,recruit_couple,recruited_place_cell,competing_context,"
          "context_free_winner,forward_mps,turn_radps,collisions\n";
}

void StepTrace::write(const Pose2D& pose, const TraceTeacher& teacher, const ControllerCommand& command,
                      const NavigatorState& state, std::uint32_t collisions) {
  const EvaluationResult& evaluation = state.evaluation;
  const ContextUpdate& context = evaluation.context;
  out_ << state.time_s << ',' << teacher.round << ',' << to_string(command.safety_stop) << ',' << pose.x_m << ',' << pose.y_m << ',' << pose.heading_rad << ','
       << teacher.desired_heading_rad << ',' << teacher.turn_axis << ',' << state.interaction << ','
       << state.obstacle_ahead << ',' << static_cast<int>(state.gripper) << ',' << state.raw_winner << ','
       << state.raw_winner_activity << ',' << state.competition.winner << ',' << state.competition.winner_activity
       << ',' << state.competition.desired_orientation_rad << ',' << context.best << ',' << context.best_activity
       << ',' << context.recognised << ',' << context.active << ',' << context.recruited << ','
       << state.inhibited_in_active << ',' << evaluation.wrong_winner << ',' << evaluation.new_correction << ','
       << evaluation.vigilance << ',' << evaluation.recruit_couple << ',' << state.recruited_place_cell << ','
       << state.competing_context << ',' << state.context_free_winner << ',' << state.motion.forward_mps << ','
       << state.motion.turn_radps << ',' << collisions << '\n';
}

}  // namespace leash::sim
