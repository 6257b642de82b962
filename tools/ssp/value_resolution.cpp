#include "tools/ssp/value_resolution.hpp"

#include <cstdio>

#include "common/error.hpp"

namespace flexarm::ssp {
namespace {

[[noreturn]] void fail(const std::string& what) { throw Error(ErrorCode::InvalidArgument, what); }

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

bool sameDimension(const md::BaseUnit& a, const md::BaseUnit& b) {
  return a.kg == b.kg && a.m == b.m && a.s == b.s && a.A == b.A && a.K == b.K && a.mol == b.mol &&
         a.cd == b.cd && a.rad == b.rad;
}

std::optional<md::BaseUnit> lookUpUnit(const std::string& name,
                                       std::initializer_list<const md::ModelDescription*> descriptions) {
  for (const md::ModelDescription* description : descriptions) {
    if (description == nullptr) continue;
    if (const md::Unit* unit = description->findUnit(name); unit != nullptr && unit->baseUnit) {
      return unit->baseUnit;
    }
  }
  return std::nullopt;
}

// The unit a value has at one point of its way, with its definition if known.
struct UnitAt {
  std::string name;
  std::optional<md::BaseUnit> definition;
};

// Where the walk along a way looks things up: the FMUs at its two ends.
struct Context {
  const md::ModelDescription* first = nullptr;
  const md::ModelDescription* last = nullptr;

  std::optional<md::BaseUnit> define(const UnitAt& unit) const {
    return unit.definition ? unit.definition : lookUpUnit(unit.name, {first, last});
  }
};

// The affine steps that take a value from unit `from` to unit `to` (none when they are the same or
// either is unknown). SSP 1.0 section 4.4.2 and FMI 2.0 section 2.2.2.
std::vector<AffineStep> unitConversion(const UnitAt& from, const UnitAt& to, const Context& context,
                                       const std::string& what) {
  if (from.name.empty() || to.name.empty() || from.name == to.name) {
    return {};
  }
  const std::optional<md::BaseUnit> a = context.define(from);
  const std::optional<md::BaseUnit> b = context.define(to);
  if (!a || !b) {
    fail(what + ": cannot convert unit '" + from.name + "' to '" + to.name + "': '" +
         (!a ? from.name : to.name) +
         "' has no definition (define it in ssd:Units, or in the FMU's UnitDefinitions), or set "
         "suppressUnitConversion='true'");
  }
  if (!sameDimension(*a, *b)) {
    fail(what + ": units '" + from.name + "' (" + describeBaseUnit(*a) + ") and '" + to.name + "' (" +
         describeBaseUnit(*b) + ") are incompatible: their SI base-unit exponents differ");
  }
  std::vector<AffineStep> steps;
  if (a->factor != 1.0 || a->offset != 0.0) {
    steps.push_back({a->factor, a->offset, false});  // to SI
  }
  if (b->factor != 1.0 || b->offset != 0.0) {
    steps.push_back({b->factor, b->offset, true});  // from SI
  }
  return steps;
}

const EnumerationDefinition* withItems(const std::optional<EnumerationDefinition>& definition) {
  return definition && !definition->items.empty() ? &*definition : nullptr;
}

IntegerTableStep enumerationTable(const EnumerationMappingTransformation& mapping,
                                  const EnumerationDefinition* source,
                                  const EnumerationDefinition* target, const std::string& what) {
  if (source == nullptr || target == nullptr) {
    fail(what + ": ssc:EnumerationMappingTransformation needs the enumeration types of both ends "
                "(from ssd:Enumerations or the FMUs' TypeDefinitions); the " +
         std::string(source == nullptr ? "source" : "target") + "'s is not known");
  }
  IntegerTableStep table;
  for (const auto& [from, to] : mapping.entries) {
    const int* a = source->valueOf(from);
    const int* b = target->valueOf(to);
    if (a == nullptr || b == nullptr) {
      fail(what + ": ssc:EnumerationMappingTransformation maps '" + from + "' to '" + to + "', but '" +
           (a == nullptr ? from + "' is not an item of enumeration '" + source->name
                         : to + "' is not an item of enumeration '" + target->name) +
           "'");
    }
    table.entries.emplace_back(*a, *b);
  }
  return table;
}

void requireType(bool fits, const Transformation& transformation, const std::string& what,
                 const char* allowed, ConnectorType carried) {
  if (!fits) {
    fail(what + ": " + std::string(elementName(transformation)) + " applies to " + allowed +
         " values, but this one carries " + std::string(toString(carried)));
  }
}

bool integral(ConnectorType type) {
  return type == ConnectorType::Integer || type == ConnectorType::Enumeration;
}

// One walk along a way: the unit and enumeration type a value has as it goes.
struct Position {
  UnitAt unit;
  std::optional<EnumerationDefinition> enumeration;
};

// The near end of a stage: what it declares overrides what the value arrived with.
void enterStage(Position& position, const ValueStep& step) {
  if (!step.from.unit.empty()) {
    position.unit = {step.from.unit, step.from.unitDefinition};
  }
  if (withItems(step.from.enumeration) != nullptr) {
    position.enumeration = step.from.enumeration;
  }
}

// The far end of a stage: what it declares, or at the last stage what the variable has.
Position farEnd(const Position& position, const ValueStep& step, bool last, const VariableEnd& to) {
  Position far = position;
  if (!step.to.unit.empty()) {
    far.unit = {step.to.unit, step.to.unitDefinition};
  } else if (last && !to.unit.empty()) {
    far.unit = {to.unit, to.unitDefinition};
  } else {
    far.unit = {};  // nothing declared: no conversion here, the value keeps its unit
  }
  if (withItems(step.to.enumeration) != nullptr) {
    far.enumeration = step.to.enumeration;
  } else if (last && to.enumeration) {
    far.enumeration = to.enumeration;
  }
  return far;
}

void leaveStage(Position& position, const Position& far) {
  if (!far.unit.name.empty()) {
    position.unit = far.unit;
  }
  if (far.enumeration) {
    position.enumeration = far.enumeration;
  }
}

}  // namespace

std::string describeBaseUnit(const md::BaseUnit& unit) {
  std::string text;
  const auto add = [&](const char* name, int exponent) {
    if (exponent != 0) {
      text += (text.empty() ? "" : " ") + std::string(name) +
              (exponent == 1 ? std::string() : std::to_string(exponent));
    }
  };
  add("kg", unit.kg);
  add("m", unit.m);
  add("s", unit.s);
  add("A", unit.A);
  add("K", unit.K);
  add("mol", unit.mol);
  add("cd", unit.cd);
  add("rad", unit.rad);
  if (text.empty()) text = "1";
  if (unit.factor != 1.0) text += ", factor " + number(unit.factor);
  if (unit.offset != 0.0) text += ", offset " + number(unit.offset);
  return text;
}

VariableEnd variableEnd(const md::ModelDescription& description,
                        const md::ScalarVariable& variable, std::string name) {
  VariableEnd end;
  end.name = std::move(name);
  end.description = &description;
  switch (variable.type) {
    case md::VariableType::Real:
      end.type = ConnectorType::Real;
      break;
    case md::VariableType::Integer:
      end.type = ConnectorType::Integer;
      break;
    case md::VariableType::Boolean:
      end.type = ConnectorType::Boolean;
      break;
    case md::VariableType::String:
      end.type = ConnectorType::String;
      break;
    case md::VariableType::Enumeration:
      end.type = ConnectorType::Enumeration;
      break;
  }
  // FMI 2.0 section 2.2.7: a variable's unit, else its declared type's.
  const md::SimpleType* declared =
      variable.declaredType.empty() ? nullptr : description.findType(variable.declaredType);
  end.unit = !variable.unit.empty() ? variable.unit : (declared != nullptr ? declared->unit : "");
  if (!end.unit.empty()) {
    end.unitDefinition = lookUpUnit(end.unit, {&description});
  }
  if (declared != nullptr && variable.type == md::VariableType::Enumeration) {
    EnumerationDefinition enumeration{declared->name, {}};
    for (const md::EnumerationItem& item : declared->items) {
      enumeration.items.emplace_back(item.name, item.value);
    }
    end.enumeration = std::move(enumeration);
  }
  return end;
}

ValueConversion resolveConversion(const VariableEnd& from, const std::vector<ValueStep>& path,
                                  const VariableEnd& to) {
  const Context context{from.description, to.description};
  ValueConversion conversion;
  Position position{{from.unit, from.unitDefinition}, from.enumeration};
  // Connections join variables of one base type (checked by the loader), so the source's type is
  // the type the values have all along the way.
  const ConnectorType type = from.type;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const ValueStep& step = path[i];
    enterStage(position, step);
    const Position far = farEnd(position, step, i + 1 == path.size(), to);
    if (!step.suppressUnitConversion && type == ConnectorType::Real) {
      for (const AffineStep& affine : unitConversion(position.unit, far.unit, context, step.what)) {
        conversion.steps.emplace_back(affine);
      }
    }
    if (step.transformation) {
      const Transformation& transformation = *step.transformation;
      if (const auto* linear = std::get_if<LinearTransformation>(&transformation)) {
        requireType(type == ConnectorType::Real, transformation, step.what, "Real", type);
        conversion.steps.emplace_back(AffineStep{linear->factor, linear->offset, false});
      } else if (const auto* booleans = std::get_if<BooleanMappingTransformation>(&transformation)) {
        requireType(type == ConnectorType::Boolean, transformation, step.what, "Boolean", type);
        conversion.steps.emplace_back(BooleanTableStep{booleans->entries});
      } else if (const auto* integers = std::get_if<IntegerMappingTransformation>(&transformation)) {
        requireType(integral(type), transformation, step.what, "Integer and Enumeration", type);
        conversion.steps.emplace_back(IntegerTableStep{integers->entries});
      } else {
        requireType(integral(type), transformation, step.what, "Enumeration", type);
        conversion.steps.emplace_back(enumerationTable(
            std::get<EnumerationMappingTransformation>(transformation),
            withItems(position.enumeration), withItems(far.enumeration), step.what));
      }
    }
    leaveStage(position, far);
  }
  return conversion;
}

ParameterData resolveParameter(const ParameterValue& parameter, const VariableEnd& to) {
  const std::string who = "parameter '" + parameter.name + "' for " + to.name;
  const Context context{to.description, nullptr};
  ParameterData data = parameter.value;
  Position position{{parameter.unit, parameter.unitDefinition}, parameter.enumerationDefinition};
  // An Enumeration item as an integer, through the type the value has at this point.
  const auto itemValue = [&](const EnumerationItemValue& item,
                             const EnumerationDefinition* type, const std::string& what) {
    if (type == nullptr) {
      fail(what + ": the enumeration value '" + item.item +
           "' needs its enumeration type (ssv:Enumerations) to become an Integer");
    }
    const int* value = type->valueOf(item.item);
    if (value == nullptr) {
      fail(what + ": '" + item.item + "' is not an item of enumeration '" + type->name + "'");
    }
    return *value;
  };
  const std::vector<ValueStep>& path = parameter.path;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const ValueStep& step = path[i];
    const std::string what = step.what + " (" + who + ")";
    enterStage(position, step);
    const Position far = farEnd(position, step, i + 1 == path.size(), to);
    if (auto* real = std::get_if<double>(&data); real != nullptr && !step.suppressUnitConversion) {
      ValueConversion conversion;
      for (const AffineStep& affine : unitConversion(position.unit, far.unit, context, what)) {
        conversion.steps.emplace_back(affine);
      }
      *real = conversion.apply(*real);
    }
    if (step.transformation) {
      const Transformation& transformation = *step.transformation;
      const ConnectorType carried = static_cast<ConnectorType>(data.index());
      if (const auto* linear = std::get_if<LinearTransformation>(&transformation)) {
        requireType(carried == ConnectorType::Real, transformation, what, "Real", carried);
        data = ValueConversion{{AffineStep{linear->factor, linear->offset, false}}}.apply(std::get<double>(data));
      } else if (const auto* booleans = std::get_if<BooleanMappingTransformation>(&transformation)) {
        requireType(carried == ConnectorType::Boolean, transformation, what, "Boolean", carried);
        data = ValueConversion{{BooleanTableStep{booleans->entries}}}.apply(std::get<bool>(data));
      } else if (const auto* integers = std::get_if<IntegerMappingTransformation>(&transformation)) {
        requireType(integral(carried), transformation, what, "Integer and Enumeration", carried);
        const int value = carried == ConnectorType::Integer
                              ? std::get<int>(data)
                              : itemValue(std::get<EnumerationItemValue>(data),
                                          withItems(position.enumeration), what);
        data = ValueConversion{{IntegerTableStep{integers->entries}}}.apply(value);
      } else {
        requireType(integral(carried), transformation, what, "Enumeration", carried);
        std::string item;
        if (const auto* named = std::get_if<EnumerationItemValue>(&data)) {
          item = named->item;
        } else {
          const EnumerationDefinition* type = withItems(position.enumeration);
          const std::string* name = type != nullptr ? type->itemOf(std::get<int>(data)) : nullptr;
          if (name == nullptr) {
            fail(what + ": the value " + std::to_string(std::get<int>(data)) +
                 " is not an item of a known enumeration type");
          }
          item = *name;
        }
        for (const auto& [source, target] :
             std::get<EnumerationMappingTransformation>(transformation).entries) {
          if (source == item) {
            item = target;
            break;
          }
        }
        data = EnumerationItemValue{item, far.enumeration ? far.enumeration->name : std::string()};
      }
    }
    leaveStage(position, far);
  }
  // The variable's own unit for a value bound to it directly (no stage): converted likewise.
  if (path.empty()) {
    if (auto* real = std::get_if<double>(&data)) {
      ValueConversion conversion;
      for (const AffineStep& affine :
           unitConversion(position.unit, {to.unit, to.unitDefinition}, context, who)) {
        conversion.steps.emplace_back(affine);
      }
      *real = conversion.apply(*real);
    }
  }
  if (const auto* item = std::get_if<EnumerationItemValue>(&data)) {
    if (to.type == ConnectorType::Enumeration) {
      return itemValue(*item, withItems(to.enumeration), who);
    }
    if (to.type == ConnectorType::Integer) {
      return itemValue(*item, withItems(position.enumeration), who);
    }
    fail(who + ": an enumeration value cannot set a " + std::string(toString(to.type)) + " variable");
  }
  return data;
}

}  // namespace flexarm::ssp
