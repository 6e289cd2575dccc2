// Hand-made MazeNamo maps that more than one test suite uses.
#pragma once

namespace flax::test_maps {

// The bundled 10x10 example (data/examples/mazenamo_10x10.map) with its goal cell (row 3,
// column 1) walled in on all four sides: unsolvable, and grounding alone already proves it.
inline constexpr const char* kWalledGoal10x10 =
    "##########\n"
    "#>.H....##\n"
    "######L###\n"
    "#G#..L...#\n"
    "####.#H#.#\n"
    "#.#..#..L#\n"
    "#.H.##.#.#\n"
    "#...#..#.#\n"
    "#L#...H..#\n"
    "##########\n";

}  // namespace flax::test_maps
