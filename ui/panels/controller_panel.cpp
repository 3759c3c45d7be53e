#include "ui/panels/controller_panel.hpp"

#include <imgui.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/base/units.hpp"
#include "ui/format.hpp"
#include "ui/panels/widgets.hpp"

namespace omnicaster {

void controller_panel(const Snapshot& s, PanelCommands& commands) {
  const ControllerGains& g = s.params.controller;
  const Limits& l = s.params.limits;
  const bool osc = s.mode == ControllerMode::operational_space;
  ImGui::Text("mode: %s", osc ? "operational space (torque)" : "kinematic (resolved rate)");
  // the gains, the ones in use bright
  const auto gain = [](bool used, const std::string& text) {
    if (used) {
      ImGui::TextUnformatted(text.c_str());
    } else {
      ImGui::TextDisabled("%s", text.c_str());
    }
  };
  gain(osc, "kp " + format_value("%.1f", g.kp) + " 1/s²");
  ImGui::SameLine();
  gain(osc, "  kv " + format_value("%.1f", g.kv) + " 1/s");
  ImGui::SameLine();
  gain(!osc, "  pose " + format_value("%.1f", g.pose_gain) + " 1/s");
  ImGui::TextDisabled("≤ %.2f m/s, %.2f rad/s; %.2f m/s², %.2f rad/s²", l.linear_speed,
                      l.angular_speed, l.linear_acceleration, l.angular_acceleration);
  ImGui::TextDisabled("φ̇ ≤ %.1f, ρ̇ ≤ %.1f rad/s; τ ≤ %.0f, %.0f N m", l.steer_rate, l.drive_rate,
                      l.steer_torque, l.drive_torque);
  // the torque law (operational space only) and how hard the wheels push against each other
  gain(osc, "torque law:");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  const std::string current(kTorqueDistributions.name(g.torque_distribution));
  if (ImGui::BeginCombo("##torque law", current.c_str())) {
    for (const TorqueDistribution d :
         {TorqueDistribution::zero_internal, TorqueDistribution::min_torque,
          TorqueDistribution::grip_balanced}) {
      const std::string name(kTorqueDistributions.name(d));
      if (ImGui::Selectable(name.c_str(), g.torque_distribution == d) &&
          g.torque_distribution != d) {
        commands.torque_distribution = d;
      }
    }
    ImGui::EndCombo();
  }

  // reference versus measured twist, in {B}
  const ImGuiTableFlags flags =
      ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_RowBg;
  if (ImGui::BeginTable("twist", 4, flags)) {
    ImGui::TableSetupColumn("{B}", ImGuiTableColumnFlags_WidthStretch, 1.2f);
    for (const char* h : {"reference", "measured", "error"}) {
      ImGui::TableSetupColumn(h, ImGuiTableColumnFlags_WidthStretch, 1.0f);
    }
    ImGui::TableHeadersRow();
    const char* names[3] = {"vx [m/s]", "vy [m/s]", "ω [rad/s]"};
    for (int k = 0; k < 3; ++k) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(names[k]);
      for (const double v : {s.reference_twist[k], s.twist[k], s.twist[k] - s.reference_twist[k]}) {
        ImGui::TableNextColumn();
        widgets::text_right(format_value("%.3f", v));
      }
    }
    ImGui::EndTable();
  }
  const double pos_err =
      std::hypot(s.pose[0] - s.reference_pose[0], s.pose[1] - s.reference_pose[1]);
  const double yaw_err = std::remainder(s.pose[2] - s.reference_pose[2], 2 * std::numbers::pi);
  const double drift = std::hypot(s.odometry_pose[0] - s.pose[0], s.odometry_pose[1] - s.pose[1]);
  ImGui::Text("pose error %s mm, %s° · internal force %s N",
              format_value("%.1f", pos_err * 1000.0).c_str(),
              format_value("%.2f", rad_to_deg(yaw_err)).c_str(),
              format_value("%.0f", s.internal_force).c_str());
  ImGui::Text("odometry drift %s mm, residual %s rad/s",
              format_value("%.1f", drift * 1000.0).c_str(),
              format_value("%.4f", s.odometry_residual).c_str());
  // what keeps the reference from the request: now, and how long each limit has so far
  ImGui::TextUnformatted(
      s.reference_limit == ReferenceLimit::none
          ? "reference as asked"
          : ("reference held by " + std::string(kReferenceLimits.name(s.reference_limit))).c_str());
  std::string held;
  for (const auto& [limit, name] : kReferenceLimits.entries) {
    const double seconds = s.reference_limit_seconds[static_cast<std::size_t>(limit)];
    if (limit == ReferenceLimit::none || seconds <= 0.0) continue;
    held +=
        (held.empty() ? "" : ", ") + std::string(name) + " " + format_value("%.1f", seconds) + " s";
  }
  ImGui::SameLine();
  ImGui::TextDisabled("· so far %s", held.empty() ? "none" : held.c_str());
}

}  // namespace omnicaster
