#include "ui/panels/wheel_dial.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace omnicaster::widgets {

namespace {
constexpr double kPi = std::numbers::pi;
using draw::Align;
}  // namespace

void wheel_dial(ImDrawList* list, const draw::Theme& theme, ImVec2 c, float radius,
                const WheelSnapshot& wheel, const Limits& limits, ImU32 colour) {
  const auto dir = [](double a) {
    return ImVec2{static_cast<float>(std::cos(a)), static_cast<float>(-std::sin(a))};
  };
  const auto at = [&](double a, float r) {
    const ImVec2 d = dir(a);
    return ImVec2{c.x + d.x * r, c.y + d.y * r};
  };
  list->AddCircleFilled(c, radius, theme.background, 24);
  list->AddCircle(c, radius, theme.frame, 24, theme.thin);
  // the steer axis' direction from the base centre: a tick on the rim
  list->AddLine(at(wheel.beta, 0.78f * radius), at(wheel.beta, radius), theme.text_dim,
                2.0f * theme.thin);

  // the wheel: a rounded bar along ψ
  const double psi = wheel.beta + wheel.steer;
  const ImVec2 u = dir(psi);
  const ImVec2 n{-u.y, u.x};
  const float half_len = 0.42f * radius;
  const float half_w = 0.13f * radius;
  const ImVec2 quad[4] = {
      {c.x - u.x * half_len - n.x * half_w, c.y - u.y * half_len - n.y * half_w},
      {c.x + u.x * half_len - n.x * half_w, c.y + u.y * half_len - n.y * half_w},
      {c.x + u.x * half_len + n.x * half_w, c.y + u.y * half_len + n.y * half_w},
      {c.x - u.x * half_len + n.x * half_w, c.y - u.y * half_len + n.y * half_w}};
  list->AddConvexPolyFilled(quad, 4, draw::with_alpha(theme.text_dim, 0.55f));
  list->AddPolyline(quad, 4, theme.text_dim, ImDrawFlags_Closed, theme.thin);

  // drive rate: an arrow along ±u, length ∝ |ρ̇| / ρ̇max
  const double drive = std::isfinite(wheel.drive_rate) ? wheel.drive_rate : 0.0;
  const float f = static_cast<float>(std::clamp(std::abs(drive) / limits.drive_rate, 0.0, 1.0));
  if (f > 0.01f) {
    const double a = drive >= 0 ? psi : psi + kPi;
    draw::arrow(list, c, at(a, (0.25f + 0.7f * f) * radius), colour, 2.0f * theme.thin,
                0.3f * radius);
  }
  // steer rate: an arc at the rim from ψ, up to ±90° at φ̇max
  const double steer = std::isfinite(wheel.steer_rate) ? wheel.steer_rate : 0.0;
  const double sweep = std::clamp(steer / limits.steer_rate, -1.0, 1.0) * kPi / 2;
  if (std::abs(sweep) > 0.01) {
    list->PathClear();
    constexpr int kArc = 16;
    for (int k = 0; k <= kArc; ++k) list->PathLineTo(at(psi + sweep * k / kArc, 0.9f * radius));
    list->PathStroke(theme.series[1], 0, 2.5f * theme.thin);
  }
  if (!wheel.in_contact) {
    draw::text(list, theme, c, "air", theme.series[4], Align::centre, Align::centre);
  }
}

}  // namespace omnicaster::widgets
