#include "app/files/world_file.hpp"

#include <algorithm>
#include <array>
#include <span>

#include <toml++/toml.h>

#include "app/files/polygon_value.hpp"
#include "app/files/robot_file.hpp"
#include "app/files/toml_helpers.hpp"
#include "core/base/units.hpp"

namespace omnicaster {
namespace {

using namespace toml_helpers;  // the parsers' shared helpers

// ---- the schema (documented in assets/worlds/*.toml)

constexpr std::array<std::string_view, 3> kTopLevelKeys = {"name", "ground", "obstacle"};
constexpr std::array<std::string_view, 2> kGroundKeys = {"friction", "rolling_resistance"};
constexpr std::array<std::string_view, 3> kCommonObstacleKeys = {"kind", "position", "yaw_deg"};
// an area routes keep out of: kind = "keep_out" and one shape
constexpr std::string_view kKeepOutKind = "keep_out";
constexpr std::array<std::string_view, 3> kKeepOutKeys = {"kind", "circle", "polygon"};

// The keys each kind of obstacle takes besides the common ones; all required.
struct KindSchema {
  ObstacleKind kind;
  std::span<const std::string_view> keys;
};
constexpr std::array<std::string_view, 4> kRampKeys = {"length", "top", "width", "height"};
constexpr std::array<std::string_view, 2> kStepKeys = {"size", "height"};
constexpr std::array<std::string_view, 2> kBumpKeys = {"radius", "length"};
constexpr std::array<std::string_view, 2> kPatchKeys = {"size", "friction"};
constexpr std::array<KindSchema, 4> kKinds = {{{ObstacleKind::ramp, kRampKeys},
                                               {ObstacleKind::step, kStepKeys},
                                               {ObstacleKind::bump, kBumpKeys},
                                               {ObstacleKind::patch, kPatchKeys}}};

std::span<const std::string_view> keys_of(ObstacleKind kind) {
  return std::ranges::find(kKinds, kind, &KindSchema::kind)->keys;
}

std::string unknown_key(std::string_view key, std::span<const std::string_view> known,
                        const std::string& where) {
  std::string message = "unknown key " + in_quotes(key) + where;
  if (const auto near = nearest(key, known))
    return message + " (did you mean '" + std::string(*near) + "'?)";
  return message + " (known keys: " + join(known) + ")";
}

// ---- reading

Ground read_ground(const toml::table& root, const Locator& at) {
  Ground g;
  const toml::node* node = root.get("ground");
  if (node == nullptr) return g;
  const toml::table* table = node->as_table();
  if (table == nullptr) at.fail(node, "ground: expected a table, got " + type_name(*node));
  for (auto&& [key, value] : *table) {
    if (!contains(kGroundKeys, key.str()))
      at.fail(&value, unknown_key(key.str(), kGroundKeys, " in [ground]"));
  }
  if (const toml::node* f = table->get("friction"))
    g.friction = to_number(*f, "ground.friction", at);
  if (const toml::node* c = table->get("rolling_resistance")) {
    g.rolling_resistance = to_number(*c, "ground.rolling_resistance", at);
  }
  return g;
}

Eigen::Vector2d pair_of(const toml::node& node, const std::string& key, const Locator& at) {
  const toml::array* list = node.as_array();
  if (list == nullptr || list->size() != 2) {
    at.fail(&node, key + ": expected an array of 2 numbers, got " +
                       (list ? std::to_string(list->size()) + " entries" : type_name(node)));
  }
  return {to_number(*list->get(0), key + "[0]", at), to_number(*list->get(1), key + "[1]", at)};
}

Obstacle read_obstacle(const toml::table& table, std::size_t index, const Locator& at) {
  const std::string prefix = "obstacle[" + std::to_string(index) + "].";
  const toml::node* kind_node = table.get("kind");
  if (kind_node == nullptr) at.fail(&table, "missing required key 'kind' in [[obstacle]]");
  const auto* kind_text = kind_node->as_string();
  if (kind_text == nullptr)
    at.fail(kind_node, prefix + "kind: expected a string, got " + type_name(*kind_node));
  const std::optional<ObstacleKind> kind = kObstacleKinds.find(kind_text->get());
  if (!kind) {
    const auto solid = kObstacleKinds.names();
    std::vector<std::string_view> names(solid.begin(), solid.end());
    names.push_back(kKeepOutKind);
    std::string message = prefix + "kind: unknown obstacle kind " + in_quotes(kind_text->get());
    if (const auto near = nearest(kind_text->get(), names)) {
      at.fail(kind_node, message + " (did you mean '" + std::string(*near) + "'?)");
    }
    at.fail(kind_node, message + " (known kinds: " + join(names) + ")");
  }

  // every key is one this kind takes
  const std::span<const std::string_view> own = keys_of(*kind);
  std::vector<std::string_view> known(kCommonObstacleKeys.begin(), kCommonObstacleKeys.end());
  known.insert(known.end(), own.begin(), own.end());
  const std::string kind_name(kObstacleKinds.name(*kind));
  for (auto&& [key, value] : table) {
    if (contains(known, key.str())) continue;
    for (const KindSchema& other : kKinds) {
      if (contains(other.keys, key.str())) {
        at.fail(&value, prefix + std::string(key.str()) + ": a " + kind_name + " has no '" +
                            std::string(key.str()) + "' (it takes: " + join(known) + ")");
      }
    }
    at.fail(&value, unknown_key(key.str(), known, " in [[obstacle]]"));
  }
  auto require = [&](std::string_view key) -> const toml::node& {
    const toml::node* node = table.get(key);
    if (node == nullptr) {
      at.fail(&table,
              "missing required key " + in_quotes(key) + " in a " + kind_name + " [[obstacle]]");
    }
    return *node;
  };
  auto number = [&](std::string_view key) {
    return to_number(require(key), prefix + std::string(key), at);
  };

  Obstacle o;
  o.kind = *kind;
  o.position = pair_of(require("position"), prefix + "position", at);
  if (const toml::node* yaw = table.get("yaw_deg"))
    o.yaw = deg_to_rad(to_number(*yaw, prefix + "yaw_deg", at));
  switch (o.kind) {
    case ObstacleKind::ramp:
      o.length = number("length");
      o.top = number("top");
      o.width = number("width");
      o.height = number("height");
      break;
    case ObstacleKind::step:
      o.size = pair_of(require("size"), prefix + "size", at);
      o.height = number("height");
      break;
    case ObstacleKind::bump:
      o.radius = number("radius");
      o.length = number("length");
      break;
    case ObstacleKind::patch:
      o.size = pair_of(require("size"), prefix + "size", at);
      o.friction = number("friction");
      break;
  }
  return o;
}

// The node a validate(World) key ("obstacle[2].height", "ground.friction") names; `index` is each
// world obstacle's index among the file's [[obstacle]] tables.
const toml::node* node_for(const toml::table& root, const std::string& key,
                           const std::vector<std::size_t>& index) {
  if (key.rfind("ground.", 0) == 0) {
    const toml::table* ground = root.get_as<toml::table>("ground");
    const toml::node* node = ground ? ground->get(key.substr(7)) : nullptr;
    return node ? node : root.get("ground");
  }
  const std::size_t open = key.find('['), close = key.find(']');
  if (key.rfind("obstacle[", 0) != 0 || close == std::string::npos) return nullptr;
  const std::size_t k = std::stoul(key.substr(open + 1, close - open - 1));
  const toml::array* list = root.get_as<toml::array>("obstacle");
  if (list == nullptr || k >= index.size() || index[k] >= list->size()) return nullptr;
  const toml::table* table = list->get(index[k])->as_table();
  const toml::node* node = table ? table->get(key.substr(close + 2)) : nullptr;
  return node ? node : list->get(index[k]);
}

}  // namespace

WorldFile parse_world_toml(std::string_view text, const std::string& source_name) {
  const Locator at(source_name);
  const toml::table root = parse_document(text, source_name);
  for (auto&& [key, node] : root) {
    if (!contains(kTopLevelKeys, key.str())) {
      at.fail(&node, key.str() == "obstacles"
                         ? "unknown key 'obstacles' (each obstacle is an [[obstacle]] table)"
                         : unknown_key(key.str(), kTopLevelKeys, ""));
    }
  }
  WorldFile out;
  out.source = source_name;
  out.world.name = read_name(root, at);
  out.world.ground = read_ground(root, at);
  if (const toml::node* node = root.get("obstacle")) {
    const toml::array* list = node->as_array();
    if (list == nullptr)
      at.fail(node,
              "obstacle: expected an array of tables ([[obstacle]]), got " + type_name(*node));
    for (std::size_t i = 0; i < list->size(); ++i) {
      const toml::table* table = list->get(i)->as_table();
      if (table == nullptr) {
        at.fail(list->get(i), "obstacle[" + std::to_string(i) + "]: expected a table, got " +
                                  type_name(*list->get(i)));
      }
      const std::string name = "obstacle[" + std::to_string(i) + "]";
      const toml::node* kind = table->get("kind");
      if (kind != nullptr && kind->value<std::string_view>() == kKeepOutKind) {
        for (auto&& [key, value] : *table) {
          if (!contains(kKeepOutKeys, key.str()))
            at.fail(&value, unknown_key(key.str(), kKeepOutKeys, " in a keep_out [[obstacle]]"));
        }
        out.keep_outs.push_back(keep_out_of(*table, name, at));
        out.keep_out_lines.push_back(line_of(*table));
        continue;
      }
      out.world.obstacles.push_back(read_obstacle(*table, i, at));
      out.obstacle_lines.push_back(line_of(*table));
      out.obstacle_index.push_back(i);
    }
  }
  if (const std::vector<ParamProblem> problems = validate(out.world); !problems.empty()) {
    // the key with the obstacle's index among the file's tables
    std::string key = problems.front().key;
    if (key.rfind("obstacle[", 0) == 0) {
      const std::size_t close = key.find(']');
      const std::size_t k = std::stoul(key.substr(9, close - 9));
      if (k < out.obstacle_index.size())
        key = "obstacle[" + std::to_string(out.obstacle_index[k]) + key.substr(close);
    }
    at.fail(node_for(root, problems.front().key, out.obstacle_index),
            key + ": " + problems.front().message);
  }
  return out;
}

std::filesystem::path resolve_world_path(const std::string& name_or_path,
                                         const std::filesystem::path& relative_to) {
  return resolve_asset_path("worlds", name_or_path, relative_to);
}

WorldFile load_world(const std::string& name_or_path, const std::filesystem::path& relative_to,
                     const std::string& field_source, int field_line, const std::string& field) {
  const std::filesystem::path path = resolve_world_path(name_or_path, relative_to);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    const std::string prefix = field.empty() ? "" : field + ": ";
    if (!is_asset_name(name_or_path)) {
      throw InputError(field_source, field_line,
                       prefix + "no world file " + in_quotes(path.string()));
    }
    const std::vector<std::string> names = asset_names(path.parent_path());
    const std::vector<std::string_view> known(names.begin(), names.end());
    std::string message = prefix + "unknown world " + in_quotes(name_or_path);
    if (const auto near = nearest(name_or_path, known)) {
      message += " (did you mean '" + std::string(*near) + "'?)";
    } else {
      message += " (known worlds: " + join(known) + ")";
    }
    throw InputError(field_source, field_line, message);
  }
  return parse_world_toml(read_text_file(path, path.string(), "world file"), path.string());
}

void check_start_clear(const WorldFile& file, const RobotParams& params) {
  const Geometry& g = params.geometry;
  const double reach = g.base_radius + g.caster_offset + g.wheel_radius;
  if (const auto k = obstacle_near(file.world, Eigen::Vector2d::Zero(), reach)) {
    throw InputError(file.source, file.obstacle_lines[*k],
                     "obstacle[" + std::to_string(file.obstacle_index[*k]) +
                         "]: lies under the start pose (the " +
                         std::string(kObstacleKinds.name(file.world.obstacles[*k].kind)) +
                         " reaches within " + number_text(reach) +
                         " m of the origin, where the wheels stand at the start; move it away)");
  }
}

}  // namespace omnicaster
