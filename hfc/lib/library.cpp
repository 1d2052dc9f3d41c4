// The callable function table: assembled once from the family files (builtins, primitives,
// operations, space maps, skeletal, convolution, noise, Bezier, attributes).
#include "hfc/lib/library.h"

#include <unordered_map>

#include "hfc/lib/lib_util.h"

namespace hfc {

namespace {
struct TableHolder {
  lib::Table table;
  std::unordered_map<std::string, size_t> index;
  TableHolder() {
    lib::addBuiltins(table);
    lib::addPrimitives(table);
    lib::addDistancePrimitives(table);
    lib::addOperations(table);
    lib::addSardf(table);
    lib::addSpaceMaps(table);
    lib::addSkeletal(table);
    lib::addConvolution(table);
    lib::addNoise(table);
    lib::addBezier(table);
    lib::addAttributes(table);
    lib::addColourMaps(table);
    for (size_t i = 0; i < table.size(); ++i) index.emplace(table[i].name, i);
  }
};
const TableHolder& holder() {
  static const TableHolder h;
  return h;
}
}  // namespace

const LibFunction* findLibFunction(std::string_view lowerName) {
  const TableHolder& h = holder();
  auto it = h.index.find(std::string(lowerName));
  return it == h.index.end() ? nullptr : &h.table[it->second];
}

std::span<const LibFunction> libFunctions() { return holder().table; }

}  // namespace hfc
