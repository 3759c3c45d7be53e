#include "app/files/trajectory_file.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <string_view>

#include "app/files/input_error.hpp"
#include "app/files/telemetry_file.hpp"

namespace omnicaster {

namespace {

using namespace toml_helpers;  // the parsers' shared helpers

constexpr std::array<std::string_view, 4> kSampleKeys = {"t", "pose", "twist", "acceleration"};
constexpr std::array<std::string_view, 10> kCsvColumns = {"t",  "x", "y",  "theta_deg", "vx",
                                                          "vy", "w", "ax", "ay",        "aw"};

// One sample's values as read (θ still in degrees), and how to blame each of them.
struct RawSample {
  double t;
  Eigen::Vector3d pose;  // x, y, θ [deg]
  std::optional<Eigen::Vector3d> twist;
  std::optional<Eigen::Vector3d> acceleration;
};
using Blame = std::function<void(std::string_view key, const std::string& message)>;

std::string range_text(double limit, std::string_view unit) {
  return "within ±" + number_text(limit) + " " + std::string(unit) + " (a physical range)";
}

// The checks shared by tables and CSV: ranges, order, consistency, the start. `blame(i, key)`
// reports a problem with sample i's key.
std::vector<TrajectorySample> checked(const std::vector<RawSample>& raw, double duration,
                                      const std::function<Blame(std::size_t)>& blame) {
  std::vector<TrajectorySample> out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const RawSample& s = raw[i];
    const Blame fail = blame(i);
    if (!(s.t >= 0.0)) fail("t", "t: must be >= 0, got " + exact_text(s.t));
    if (s.t > duration) {
      fail("t", "t: " + exact_text(s.t) +
                    " is past the end of the script (duration = " + exact_text(duration) + ")");
    }
    if (i > 0 && !(s.t > raw[i - 1].t)) {
      fail("t", "t: " + exact_text(s.t) + " is not after the previous sample's t = " +
                    exact_text(raw[i - 1].t) + " (samples in strictly increasing time)");
    }
    for (int c = 0; c < 2; ++c) {
      if (!(std::abs(s.pose[c]) <= kMaxTrajectoryCoordinate))
        fail("pose", std::string("pose: ") + (c == 0 ? "x" : "y") + " must be " +
                         range_text(kMaxTrajectoryCoordinate, "m") + ", got " +
                         number_text(s.pose[c]));
    }
    if (!(std::abs(s.pose[2]) <= kMaxTrajectoryHeadingDeg))
      fail("pose", "pose: theta_deg must be " + range_text(kMaxTrajectoryHeadingDeg, "degrees") +
                       ", got " + number_text(s.pose[2]));
    if (s.twist.has_value() != raw[0].twist.has_value()) {
      fail(s.twist ? "twist" : "t", "twist: give it on every sample or on none (sample 0 " +
                                        std::string(raw[0].twist ? "has" : "has none") + ")");
    }
    if (s.acceleration.has_value() != raw[0].acceleration.has_value()) {
      fail(s.acceleration ? "acceleration" : "t",
           "acceleration: give it on every sample or on none (sample 0 " +
               std::string(raw[0].acceleration ? "has" : "has none") + ")");
    }
    if (s.acceleration && !s.twist)
      fail("acceleration", "acceleration: needs the twist it is the rate of");
    if (s.twist && !(s.twist->cwiseAbs().array() <= kMaxTrajectoryRate).all())
      fail("twist",
           "twist: every component must be " + range_text(kMaxTrajectoryRate, "m/s or rad/s"));
    if (s.acceleration && !(s.acceleration->cwiseAbs().array() <= kMaxTrajectoryRateOfRate).all())
      fail("acceleration", "acceleration: every component must be " +
                               range_text(kMaxTrajectoryRateOfRate, "m/s² or rad/s²"));
    out.push_back({s.t, Pose2(s.pose[0], s.pose[1], deg_to_rad(s.pose[2])),
                   s.twist ? std::optional<Twist>(*s.twist) : std::nullopt,
                   s.acceleration ? std::optional<TwistRate>(*s.acceleration) : std::nullopt});
  }
  // the base starts at rest at the origin: the trajectory must start there
  const RawSample& first = raw.front();
  if (first.pose.head<2>().norm() > kTrajectoryStartDistance ||
      std::abs(first.pose[2]) > kTrajectoryStartHeadingDeg) {
    blame(0)("pose", "pose: the trajectory starts at (" + number_text(first.pose[0]) + ", " +
                         number_text(first.pose[1]) + ", " + number_text(first.pose[2]) +
                         "°), but the base starts at (0, 0, 0°): start it there (within " +
                         number_text(kTrajectoryStartDistance * 1e3) + " mm and " +
                         number_text(kTrajectoryStartHeadingDeg) + "°)");
  }
  if (first.twist && first.twist->cwiseAbs().maxCoeff() > kTrajectoryStartSpeed) {
    blame(0)("twist",
             "twist: the trajectory starts moving, but the base starts at rest: give "
             "the first sample a zero twist");
  }
  return out;
}

// Three finite numbers of an array node.
Eigen::Vector3d triple(const toml::node& node, const std::string& key, std::string_view names,
                       const Locator& at) {
  const toml::array* list = node.as_array();
  if (list == nullptr || list->size() != 3) {
    at.fail(&node, key + ": expected an array of 3 numbers (" + std::string(names) + "), got " +
                       (list ? std::to_string(list->size()) + " entries" : type_name(node)));
  }
  Eigen::Vector3d v;
  for (std::size_t k = 0; k < 3; ++k) {
    v[static_cast<Eigen::Index>(k)] =
        to_number(*list->get(k), key + "[" + std::to_string(k) + "]", at);
  }
  return v;
}

}  // namespace

std::vector<TrajectorySample> read_sample_tables(const toml::node& node,
                                                 const toml_helpers::Locator& at, double duration) {
  const toml::array* list = node.as_array();
  if (list == nullptr || list->empty()) {
    at.fail(&node, "sample: expected [[sample]] tables, got " + type_name(node));
  }
  std::vector<RawSample> raw;
  std::vector<const toml::table*> tables;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::table* table = list->get(i)->as_table();
    if (table == nullptr) {
      at.fail(list->get(i), "sample[" + std::to_string(i) + "]: expected a table, got " +
                                type_name(*list->get(i)));
    }
    for (auto&& [key, value] : *table) {
      if (!contains(kSampleKeys, key.str())) {
        at.fail(&value, "unknown key " + in_quotes(key.str()) + " in [[sample]]" +
                            did_you_mean_or(key.str(), kSampleKeys,
                                            " (known keys: " + join(kSampleKeys) + ")"));
      }
    }
    const toml::node* t = table->get("t");
    const toml::node* pose = table->get("pose");
    if (t == nullptr) at.fail(table, "missing required key 't' in [[sample]]");
    if (pose == nullptr) at.fail(table, "missing required key 'pose' in [[sample]]");
    RawSample s{to_number(*t, "t", at), triple(*pose, "pose", "x, y, theta_deg", at), {}, {}};
    if (const toml::node* v = table->get("twist")) s.twist = triple(*v, "twist", "vx, vy, w", at);
    if (const toml::node* a = table->get("acceleration")) {
      s.acceleration = triple(*a, "acceleration", "d(vx)/dt, d(vy)/dt, dw/dt", at);
    }
    raw.push_back(s);
    tables.push_back(table);
  }
  return checked(raw, duration, [&](std::size_t i) -> Blame {
    return [&at, table = tables[i]](std::string_view key, const std::string& message) {
      const toml::node* value = table->get(key);
      at.fail(value != nullptr ? value : table, message);
    };
  });
}

std::vector<TrajectorySample> load_trajectory_csv(const std::filesystem::path& path,
                                                  double duration) {
  const TelemetryTable table = load_telemetry_csv(path);
  const std::string& source = table.source;
  std::array<std::optional<std::size_t>, kCsvColumns.size()> column;
  for (std::size_t k = 0; k < table.columns.size(); ++k) {
    const std::string& name = table.columns[k];
    const auto known = std::ranges::find(kCsvColumns, name);
    if (known == kCsvColumns.end()) {
      throw InputError(
          source, 1,
          "unknown column " + in_quotes(name) +
              did_you_mean_or(name, kCsvColumns, " (known columns: " + join(kCsvColumns) + ")"));
    }
    std::optional<std::size_t>& slot =
        column[static_cast<std::size_t>(known - kCsvColumns.begin())];
    if (slot) throw InputError(source, 1, "column " + in_quotes(name) + " is given twice");
    slot = k;
  }
  for (std::size_t c = 0; c < 4; ++c) {
    if (!column[c]) {
      throw InputError(source, 1,
                       "missing column " + in_quotes(kCsvColumns[c]) +
                           " (a trajectory needs t, x, y, theta_deg; optionally vx, vy, w and "
                           "with them ax, ay, aw)");
    }
  }
  // the optional groups: all three or none
  for (const std::size_t first : {std::size_t{4}, std::size_t{7}}) {
    const int given = static_cast<int>(column[first].has_value()) +
                      static_cast<int>(column[first + 1].has_value()) +
                      static_cast<int>(column[first + 2].has_value());
    if (given != 0 && given != 3) {
      throw InputError(source, 1,
                       "columns " + std::string(kCsvColumns[first]) + ", " +
                           std::string(kCsvColumns[first + 1]) + ", " +
                           std::string(kCsvColumns[first + 2]) + ": give all three or none");
    }
  }
  std::vector<RawSample> raw;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<double>& row = table.rows[r];
    const auto cell = [&](std::size_t c) {
      const double v = row[*column[c]];
      if (std::isnan(v)) {  // (the reader refuses every other non-finite cell)
        throw InputError(source, table.lines[r],
                         "column " + in_quotes(kCsvColumns[c]) + ": empty (every sample needs it)");
      }
      return v;
    };
    const auto triple_at = [&](std::size_t c) {
      return Eigen::Vector3d(cell(c), cell(c + 1), cell(c + 2));
    };
    RawSample s{cell(0), triple_at(1), {}, {}};
    if (column[4]) s.twist = triple_at(4);
    if (column[7]) s.acceleration = triple_at(7);
    raw.push_back(s);
  }
  return checked(raw, duration, [&](std::size_t i) -> Blame {
    return [&source, line = table.lines[i]](std::string_view, const std::string& message) {
      throw InputError(source, line, message);
    };
  });
}

std::string format_sample_tables(const std::vector<TrajectorySample>& samples) {
  const auto triple_text = [](const Eigen::Vector3d& v) {
    return "[" + float_text(v[0]) + ", " + float_text(v[1]) + ", " + float_text(v[2]) + "]";
  };
  std::string out;
  for (const TrajectorySample& s : samples) {
    out += "\n[[sample]]\nt = " + float_text(s.t) + "\npose = " +
           triple_text(Eigen::Vector3d(s.pose[0], s.pose[1], degrees_for(s.pose[2]))) + "\n";
    if (s.twist) out += "twist = " + triple_text(*s.twist) + "\n";
    if (s.acceleration) out += "acceleration = " + triple_text(*s.acceleration) + "\n";
  }
  return out;
}

}  // namespace omnicaster
