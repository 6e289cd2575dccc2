// Map invariants and the text and JSON formats (docs/mazenamo.md).
#include <nlohmann/json.hpp>
#include <cstdio>
#include <string>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"
#include "jsonio/read.hpp"
#include "mazenamo/internal.hpp"

namespace flax::mazenamo {

namespace {

// One character per cell: terrain, with goal and robot folded in (docs/mazenamo.md).
char terrain_char(Terrain terrain, bool goal) {
  switch (terrain) {
    case Terrain::kFloor: return goal ? 'G' : '.';
    case Terrain::kWall: return '#';
    case Terrain::kHeavy: return goal ? 'h' : 'H';
    case Terrain::kLight: return goal ? 'l' : 'L';
    case Terrain::kLightOnHeavy: return goal ? 'x' : 'X';
  }
  return '?';
}

constexpr char kRobotOnFloor[4] = {'^', '>', 'v', '<'};
constexpr char kRobotOnGoal[4] = {'N', 'E', 'S', 'W'};

struct CellChar {
  Terrain terrain = Terrain::kFloor;
  bool goal = false;
  int robot_heading = -1;  // >= 0: the robot stands here facing this way
};

bool decode_char(char c, CellChar* out) {
  *out = CellChar{};
  switch (c) {
    case '.': return true;
    case 'G': out->goal = true; return true;
    case '#': out->terrain = Terrain::kWall; return true;
    case 'H': out->terrain = Terrain::kHeavy; return true;
    case 'h': out->terrain = Terrain::kHeavy; out->goal = true; return true;
    case 'L': out->terrain = Terrain::kLight; return true;
    case 'l': out->terrain = Terrain::kLight; out->goal = true; return true;
    case 'X': out->terrain = Terrain::kLightOnHeavy; return true;
    case 'x': out->terrain = Terrain::kLightOnHeavy; out->goal = true; return true;
    default: break;
  }
  for (int h = 0; h < 4; ++h) {
    if (c == kRobotOnFloor[h]) { out->robot_heading = h; return true; }
    if (c == kRobotOnGoal[h]) { out->robot_heading = h; out->goal = true; return true; }
  }
  return false;
}

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& what) {
  throw ParseError(SourceLocation{file, line, column}, what);
}

std::string trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return std::string(s.substr(b, e - b));
}

Heading heading_from_string(const std::string& name, const std::string& file) {
  for (int h = 0; h < 4; ++h) {
    if (name == to_string(static_cast<Heading>(h))) return static_cast<Heading>(h);
  }
  fail(file, 0, 0, "unknown heading \"" + name + "\", expected up, right, down or left");
}

}  // namespace

const char* to_string(Heading heading) {
  switch (heading) {
    case Heading::kUp: return "up";
    case Heading::kRight: return "right";
    case Heading::kDown: return "down";
    case Heading::kLeft: return "left";
  }
  return "?";
}

void check_map(const Map& map, const std::string& label) {
  auto bad = [&](const std::string& what) {
    throw FlaxError(ExitCode::kBadInput, label + ": invalid MazeNamo map: " + what);
  };
  if (map.size < 1) bad("size must be at least 1");
  if (static_cast<int64_t>(map.cells.size()) != static_cast<int64_t>(map.size) * map.size) {
    bad("expected " + std::to_string(map.size * map.size) + " cells, found " +
        std::to_string(map.cells.size()));
  }
  int cells = map.size * map.size;
  if (map.robot < 0 || map.robot >= cells) bad("robot is off the grid");
  if (map.goal < 0 || map.goal >= cells) bad("goal is off the grid");
  if (map.cells[map.robot] != Terrain::kFloor) bad("the robot must stand on a floor cell");
  if (map.cells[map.goal] == Terrain::kWall) bad("the goal lies on a wall");
  if (static_cast<int>(map.heading) > 3) bad("unknown heading");
}

std::string map_to_text(const Map& map) {
  std::string text;
  text.reserve(static_cast<size_t>(map.size) * (map.size + 1) + 16);
  for (int row = 0; row < map.size; ++row) {
    for (int col = 0; col < map.size; ++col) {
      int cell = map.index(row, col);
      bool goal = cell == map.goal;
      if (cell == map.robot) {
        int h = static_cast<int>(map.heading);
        text += goal ? kRobotOnGoal[h] : kRobotOnFloor[h];
      } else {
        text += terrain_char(map.cells[cell], goal);
      }
    }
    text += '\n';
  }
  if (map.holding_light) text += "holding: light\n";
  return text;
}

Map parse_map_text(std::string_view text, const std::string& file) {
  Map map;
  std::vector<std::string> rows;
  int robots = 0, goals = 0;
  int line_number = 0;
  size_t pos = 0;
  bool grid_done = false;
  int first_row_line = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view raw = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    std::string line = trim(raw);
    if (line.empty()) {
      if (!rows.empty()) grid_done = true;
      if (end == text.size()) break;
      continue;
    }
    if (line[0] == ';') continue;
    if (line.find(':') != std::string::npos) {
      grid_done = true;
      std::string key = trim(line.substr(0, line.find(':')));
      std::string value = trim(line.substr(line.find(':') + 1));
      if (key == "holding") {
        if (value == "light") {
          map.holding_light = true;
        } else if (value != "nothing") {
          fail(file, line_number, static_cast<int>(raw.find(value, raw.find(':'))) + 1,
               "unknown held object \"" + value + "\", expected light or nothing");
        }
      } else {
        fail(file, line_number, 1, "unknown setting \"" + key + "\", expected holding");
      }
      continue;
    }
    if (grid_done) fail(file, line_number, 1, "grid row after the end of the grid");
    if (rows.empty()) first_row_line = line_number;
    // Columns are counted in the untrimmed line so that messages point at the character.
    size_t lead = raw.find_first_not_of(" \t");
    for (size_t i = 0; i < line.size(); ++i) {
      CellChar cell;
      if (!decode_char(line[i], &cell)) {
        // A byte that does not print (binary junk, a stray carriage return) is named by its
        // value, so the message stays one readable line.
        const auto byte = static_cast<unsigned char>(line[i]);
        char shown[8];
        if (byte >= 0x20 && byte < 0x7f) {
          std::snprintf(shown, sizeof shown, "'%c'", line[i]);
        } else {
          std::snprintf(shown, sizeof shown, "0x%02x", byte);
        }
        fail(file, line_number, static_cast<int>(lead + i) + 1,
             std::string("unknown map character ") + shown +
                 ", expected one of # . H L X G h l x ^ > v < N E S W");
      }
    }
    if (!rows.empty() && line.size() != rows[0].size()) {
      fail(file, line_number, 1,
           "row has " + std::to_string(line.size()) + " cells, expected " +
               std::to_string(rows[0].size()) + " like the first row");
    }
    rows.push_back(line);
    if (end == text.size()) break;
  }
  if (rows.empty()) fail(file, 1, 1, "empty map, expected rows of cells");
  if (rows.size() != rows[0].size()) {
    fail(file, first_row_line, 1,
         "map is " + std::to_string(rows[0].size()) + " wide but " + std::to_string(rows.size()) +
             " high, expected a square grid");
  }
  map.size = static_cast<int>(rows.size());
  map.cells.resize(static_cast<size_t>(map.size) * map.size);
  for (int row = 0; row < map.size; ++row) {
    for (int col = 0; col < map.size; ++col) {
      CellChar cell;
      decode_char(rows[row][col], &cell);
      int index = map.index(row, col);
      map.cells[index] = cell.terrain;
      if (cell.goal) {
        if (++goals > 1) fail(file, first_row_line + row, col + 1, "a second goal, expected one");
        map.goal = index;
      }
      if (cell.robot_heading >= 0) {
        if (++robots > 1) fail(file, first_row_line + row, col + 1, "a second robot, expected one");
        map.robot = index;
        map.heading = static_cast<Heading>(cell.robot_heading);
      }
    }
  }
  if (robots == 0) fail(file, first_row_line, 1, "no robot (^ > v < or N E S W on the goal)");
  if (goals == 0) fail(file, first_row_line, 1, "no goal (G, or h l x N E S W on it)");
  check_map(map, file);
  return map;
}

std::string map_to_json(const Map& map) {
  nlohmann::ordered_json json;
  json["format"] = "flax-mazenamo-map";
  json["version"] = 1;
  json["size"] = map.size;
  nlohmann::ordered_json grid = nlohmann::ordered_json::array();
  for (int row = 0; row < map.size; ++row) {
    std::string line;
    for (int col = 0; col < map.size; ++col) line += terrain_char(map.at(row, col), false);
    grid.push_back(line);
  }
  json["grid"] = grid;
  json["robot"] = {{"row", map.row(map.robot)},
                   {"col", map.col(map.robot)},
                   {"heading", to_string(map.heading)}};
  json["goal"] = {{"row", map.row(map.goal)}, {"col", map.col(map.goal)}};
  json["holding"] = map.holding_light ? "light" : "nothing";
  return json.dump(2) + "\n";
}

Map parse_map_json(std::string_view text, const std::string& file) {
  const nlohmann::json json = jsonio::parse(text, file, "a MazeNamo map object");
  auto need = [&](const nlohmann::json& object, const char* key) -> const nlohmann::json& {
    if (!object.is_object() || !object.contains(key)) {
      fail(file, 0, 0, std::string("missing \"") + key + "\" in the MazeNamo map JSON");
    }
    return object.at(key);
  };
  auto need_int = [&](const nlohmann::json& object, const char* key) {
    const nlohmann::json& value = need(object, key);
    if (!value.is_number_integer()) fail(file, 0, 0, std::string("\"") + key + "\" must be an integer");
    return value.get<int64_t>();
  };
  int64_t size = need_int(json, "size");
  if (size < 1 || size > 4096) fail(file, 0, 0, "\"size\" must be between 1 and 4096");
  const nlohmann::json& grid = need(json, "grid");
  if (!grid.is_array() || static_cast<int64_t>(grid.size()) != size) {
    fail(file, 0, 0, "\"grid\" must be an array of " + std::to_string(size) + " rows");
  }
  Map map;
  map.size = static_cast<int>(size);
  map.cells.resize(static_cast<size_t>(size * size));
  for (int row = 0; row < map.size; ++row) {
    if (!grid[row].is_string() || static_cast<int64_t>(grid[row].get<std::string>().size()) != size) {
      fail(file, 0, 0, "grid row " + std::to_string(row) + " must be a string of " +
                           std::to_string(size) + " cells");
    }
    std::string line = grid[row].get<std::string>();
    for (int col = 0; col < map.size; ++col) {
      CellChar cell;
      if (!decode_char(line[col], &cell) || cell.goal || cell.robot_heading >= 0) {
        fail(file, 0, 0, std::string("grid row ") + std::to_string(row) + " column " +
                             std::to_string(col) + ": unknown terrain '" + line[col] +
                             "', expected one of # . H L X");
      }
      map.cells[map.index(row, col)] = cell.terrain;
    }
  }
  auto cell_of = [&](const nlohmann::json& object, const char* what) {
    int64_t row = need_int(object, "row"), col = need_int(object, "col");
    if (row < 0 || row >= size || col < 0 || col >= size) {
      fail(file, 0, 0, std::string(what) + " is off the grid");
    }
    return static_cast<int>(row * size + col);
  };
  const nlohmann::json& robot = need(json, "robot");
  map.robot = cell_of(robot, "robot");
  const nlohmann::json& heading = need(robot, "heading");
  if (!heading.is_string()) fail(file, 0, 0, "\"heading\" must be a string");
  map.heading = heading_from_string(heading.get<std::string>(), file);
  map.goal = cell_of(need(json, "goal"), "goal");
  if (json.contains("holding")) {
    const nlohmann::json& holding = json.at("holding");
    if (holding == "light") {
      map.holding_light = true;
    } else if (holding != "nothing") {
      fail(file, 0, 0, "\"holding\" must be \"light\" or \"nothing\"");
    }
  }
  check_map(map, file);
  return map;
}

Map load_map(const std::string& path) {
  std::string text = read_text_file(path);
  size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') return parse_map_json(text, path);
  return parse_map_text(text, path);
}

}  // namespace flax::mazenamo
