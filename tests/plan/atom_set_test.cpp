// AtomSet's two representations against a std::set under the same random operations.
#include "plan/atom_set.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

namespace flax::plan_internal {
namespace {

Domain domain_with_arities(const std::vector<int>& arities) {
  Domain domain;
  domain.types.push_back(Type{"object", -1});
  for (size_t i = 0; i < arities.size(); ++i) {
    Predicate predicate;
    predicate.name = fmt::format("p{}", i);
    predicate.parameter_types.assign(arities[i], TypeSpec{0});
    predicate.parameter_names.assign(arities[i], "?x");
    domain.predicates.push_back(predicate);
  }
  return domain;
}

void check_against_reference(const Domain& domain, int num_objects, bool force_generic,
                             bool expect_packed) {
  AtomSet atoms(domain, num_objects, force_generic);
  EXPECT_EQ(atoms.packed(), expect_packed);
  std::set<std::vector<int32_t>> reference;  // predicate, then arguments
  std::mt19937 random(7);
  for (int round = 0; round < 20000; ++round) {
    const int predicate = static_cast<int>(random() % domain.predicates.size());
    std::vector<int32_t> key{predicate};
    for (int k = 0; k < domain.predicates[predicate].arity(); ++k) {
      // Few distinct values, so that inserts, erases and lookups hit each other often.
      key.push_back(static_cast<int32_t>(random() % 3) * (num_objects - 1) / 2);
    }
    const std::span<const ObjectId> args(key.data() + 1, key.size() - 1);
    switch (random() % 3) {
      case 0:
        atoms.insert(predicate, args);
        reference.insert(key);
        break;
      case 1:
        atoms.erase(predicate, args);
        reference.erase(key);
        break;
      default:
        ASSERT_EQ(atoms.contains(predicate, args), reference.count(key) > 0) << round;
    }
    ASSERT_EQ(atoms.size(), reference.size());
  }
}

TEST(AtomSet, PackedMatchesAReferenceSet) {
  check_against_reference(domain_with_arities({0, 1, 2, 2, 3}), 3000, false, true);
}

TEST(AtomSet, GenericMatchesAReferenceSet) {
  check_against_reference(domain_with_arities({0, 1, 2, 2, 3}), 3000, true, false);
}

TEST(AtomSet, FallsBackWhenAtomsDoNotFitSixtyFourBits) {
  // Arity 5 with 2^20 objects needs 100 bits.
  check_against_reference(domain_with_arities({1, 5}), 1 << 20, false, false);
}

TEST(AtomSet, AtomsOfDifferentAritiesNeverCollide) {
  const Domain domain = domain_with_arities({1, 2});
  AtomSet atoms(domain, 4);
  const std::vector<ObjectId> one{1};
  const std::vector<ObjectId> two{0, 1};
  atoms.insert(0, one);
  EXPECT_FALSE(atoms.contains(1, two));
  EXPECT_TRUE(atoms.contains(0, one));
}

TEST(AtomSet, GrowsPastItsFirstTableOrReservesAhead) {
  const Domain domain = domain_with_arities({2});
  for (bool reserve : {false, true}) {
    AtomSet atoms(domain, 1000);
    if (reserve) atoms.reserve(1000);
    for (ObjectId a = 0; a < 1000; ++a) atoms.insert(0, std::vector<ObjectId>{a, 999 - a});
    EXPECT_EQ(atoms.size(), 1000u);
    for (ObjectId a = 0; a < 1000; ++a) {
      EXPECT_TRUE(atoms.contains(0, std::vector<ObjectId>{a, 999 - a}));
      EXPECT_FALSE(atoms.contains(0, std::vector<ObjectId>{a, (1000 - a) % 1000}));
    }
  }
}

}  // namespace
}  // namespace flax::plan_internal
