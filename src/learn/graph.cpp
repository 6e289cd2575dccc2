// The relational graph of a lifted task (contract in include/flax/learn.hpp).
#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "flax/errors.hpp"
#include "flax/learn.hpp"

namespace flax {
namespace {

void refuse_high_arity(const Domain& domain) {
  for (const Predicate& predicate : domain.predicates) {
    if (predicate.arity() > 2) {
      throw FlaxError(ExitCode::kUnsupported,
                      "object importance: predicate '" + predicate.name + "' of domain '" +
                          domain.name + "' has arity " + std::to_string(predicate.arity()) +
                          "; the relational graph supports predicates of arity 0, 1 and 2");
    }
  }
}

void append_missing(std::vector<std::string>& names, const std::string& name) {
  if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
}

int index_of(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace

void Vocabulary::extend(const Domain& domain) {
  refuse_high_arity(domain);
  for (const Type& type : domain.types) append_missing(types, type.name);
  for (const Predicate& predicate : domain.predicates) {
    if (predicate.arity() == 1) append_missing(unary_predicates, predicate.name);
    if (predicate.arity() == 2) append_missing(binary_predicates, predicate.name);
  }
}

Vocabulary Vocabulary::from_tasks(const std::vector<const LiftedTask*>& tasks) {
  Vocabulary vocabulary;
  const Domain* last = nullptr;
  for (const LiftedTask* task : tasks) {
    if (task->domain.get() == last) continue;  // tasks of one parse share their Domain
    last = task->domain.get();
    vocabulary.extend(*last);
  }
  return vocabulary;
}

RelationalGraph build_graph(const LiftedTask& task, const Vocabulary& vocabulary) {
  const Domain& domain = *task.domain;
  refuse_high_arity(domain);

  // Domain ids -> feature columns, -1 for names the vocabulary lacks.
  std::vector<int> type_column(domain.types.size(), -1);
  for (size_t t = 0; t < domain.types.size(); ++t) {
    // The nearest ancestor the vocabulary knows stands in for an unknown type.
    for (TypeId walk = static_cast<TypeId>(t); walk >= 0 && type_column[t] < 0;
         walk = domain.types[walk].parent) {
      type_column[t] = index_of(vocabulary.types, domain.types[walk].name);
    }
  }
  std::vector<int> unary_column(domain.predicates.size(), -1);
  std::vector<int> binary_column(domain.predicates.size(), -1);
  for (size_t p = 0; p < domain.predicates.size(); ++p) {
    const Predicate& predicate = domain.predicates[p];
    if (predicate.arity() == 1) unary_column[p] = index_of(vocabulary.unary_predicates, predicate.name);
    if (predicate.arity() == 2)
      binary_column[p] = index_of(vocabulary.binary_predicates, predicate.name);
  }

  RelationalGraph graph;
  graph.num_nodes = task.num_objects();
  graph.node_feature_size = vocabulary.node_feature_size();
  graph.edge_feature_size = vocabulary.edge_feature_size();
  const int num_types = static_cast<int>(vocabulary.types.size());
  const int num_unary = static_cast<int>(vocabulary.unary_predicates.size());
  graph.node_features.assign(static_cast<size_t>(graph.num_nodes) * graph.node_feature_size, 0.f);
  auto node_feature = [&](ObjectId object, int column) -> float& {
    return graph.node_features[static_cast<size_t>(object) * graph.node_feature_size + column];
  };
  for (ObjectId o = 0; o < graph.num_nodes; ++o) {
    const TypeId type = task.object_types[o];
    if (type >= 0 && type < static_cast<TypeId>(type_column.size()) && type_column[type] >= 0)
      node_feature(o, type_column[type]) = 1.f;
  }

  // Binary atoms: (sender, receiver, feature column) triples, then one edge per distinct pair.
  struct Mark {
    ObjectId sender;
    ObjectId receiver;
    int column;
  };
  std::vector<Mark> marks;
  auto note = [&](const GroundAtom& atom, int unary_offset, int binary_offset) {
    if (atom.predicate < 0 || atom.predicate >= static_cast<PredicateId>(domain.predicates.size()))
      return;  // equality or out of range: no feature
    if (atom.args.size() == 1) {
      const int column = unary_column[atom.predicate];
      if (column >= 0) node_feature(atom.args[0], num_types + unary_offset + column) = 1.f;
    } else if (atom.args.size() == 2) {
      const int column = binary_column[atom.predicate];
      const ObjectId a = atom.args[0];
      const ObjectId b = atom.args[1];
      if (column < 0 || a == b) return;
      marks.push_back({a, b, 4 * column + binary_offset});      // p(a, b) on edge a->b
      marks.push_back({b, a, 4 * column + binary_offset + 1});  // read backwards on edge b->a
    }
  };
  for (const GroundAtom& atom : task.init) note(atom, 0, 0);
  for (const GoalLiteral& literal : task.goal) {
    if (!literal.negated) note(literal.atom, num_unary, 2);
  }

  std::sort(marks.begin(), marks.end(), [](const Mark& x, const Mark& y) {
    return std::pair(x.sender, x.receiver) < std::pair(y.sender, y.receiver);
  });
  for (size_t i = 0; i < marks.size(); ++i) {
    const bool new_edge = i == 0 || marks[i].sender != marks[i - 1].sender ||
                          marks[i].receiver != marks[i - 1].receiver;
    if (new_edge) {
      graph.senders.push_back(marks[i].sender);
      graph.receivers.push_back(marks[i].receiver);
      graph.edge_features.resize(graph.edge_features.size() + graph.edge_feature_size, 0.f);
    }
    graph.edge_features[(graph.senders.size() - 1) * graph.edge_feature_size + marks[i].column] =
        1.f;
  }
  graph.num_edges = static_cast<int>(graph.senders.size());
  return graph;
}

}  // namespace flax
