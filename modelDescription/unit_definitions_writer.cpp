#include "modelDescription/unit_definitions_writer.hpp"

#include <string>
#include <utility>

namespace flexarm::md::xml {

void writeUnitDefinitions(TextWriter& w, const std::vector<Unit>& units) {
  if (units.empty()) return;
  w.start("UnitDefinitions");
  for (const Unit& unit : units) {
    w.at("unit '" + unit.name + "'");
    w.start("Unit");
    w.text("name", unit.name);
    if (unit.baseUnit) {
      const BaseUnit& b = *unit.baseUnit;
      w.start("BaseUnit");
      // Exponents and conversion only where they differ from the schema defaults (0, factor 1, offset 0).
      const std::pair<const char*, int> exponents[] = {{"kg", b.kg}, {"m", b.m},     {"s", b.s},   {"A", b.A},
                                                       {"K", b.K},   {"mol", b.mol}, {"cd", b.cd}, {"rad", b.rad}};
      for (const auto& [name, exponent] : exponents)
        if (exponent != 0) w.integer(name, exponent);
      if (b.factor != 1.0) w.number("factor", b.factor);
      if (b.offset != 0.0) w.number("offset", b.offset);
      w.end();
    }
    for (const DisplayUnit& display : unit.displayUnits) {
      w.start("DisplayUnit");
      w.text("name", display.name);
      w.number("factor", display.factor);
      w.number("offset", display.offset);
      w.end();
    }
    w.end();
  }
  w.end();
}

}  // namespace flexarm::md::xml
