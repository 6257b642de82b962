// The derivatives of an FMI 3.0 instance: directional and adjoint derivatives (section 2.2.12)
// from the slave's partial derivatives, through the generic instance (which checks the knowns and
// unknowns as FMI 2.0's fmi2GetDirectionalDerivative does), and the time derivatives of continuous
// outputs (section 4.1.2, fmi3GetOutputDerivatives) from Slave::outputDerivative.
#include "fmu/fmi3_instance.hpp"
#include "fmu/fmi3_instance_calls.hpp"

namespace flexarm::fmu {

fmi3Status Fmi3Instance::getDirectionalDerivative(const fmi3ValueReference unknowns[], size_t nUnknowns,
                                                  const fmi3ValueReference knowns[], size_t nKnowns,
                                                  const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                                  size_t nSensitivity) noexcept {
  return run(Fmi3Call::GetDirectionalDerivative, false, [&] {
    if (!definition_.description().coSimulation.providesDirectionalDerivatives)
      throw Error(ErrorCode::Unsupported, "not provided by this FMU (providesDirectionalDerivatives = false)");
    // Section 2.2.12: seed has one value per element of the knowns, sensitivity per element of the unknowns.
    expand(Fmi3Call::GetDirectionalDerivative, knowns, nKnowns, md::Fmi3ExportType::Float64, nSeed, seed);
    if (references_.size() != elements_.size()) throw refusal("'time' is not among the knowns of any unknown");
    knownReferences_ = references_;
    expand(Fmi3Call::GetDirectionalDerivative, unknowns, nUnknowns, md::Fmi3ExportType::Float64, nSensitivity, sensitivity);
    if (references_.size() != elements_.size()) throw refusal("'time' is not an unknown");
    return fromInner(inner_->getDirectionalDerivative(references_.data(), references_.size(), knownReferences_.data(),
                                                      knownReferences_.size(), seed, sensitivity));
  });
}

fmi3Status Fmi3Instance::getAdjointDerivative(const fmi3ValueReference unknowns[], size_t nUnknowns,
                                              const fmi3ValueReference knowns[], size_t nKnowns,
                                              const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                              size_t nSensitivity) noexcept {
  // The inner directional calls log their own lines: muted, this call is logged here.
  return run(Fmi3Call::GetAdjointDerivative, true, [&] {
    if (!definition_.description().coSimulation.providesAdjointDerivatives)
      throw Error(ErrorCode::Unsupported, "not provided by this FMU (providesAdjointDerivatives = false)");
    // Section 2.2.12.2: sensitivity^T = seed^T J, seed over the unknowns, sensitivity over the knowns.
    expand(Fmi3Call::GetAdjointDerivative, knowns, nKnowns, md::Fmi3ExportType::Float64, nSensitivity, sensitivity);
    if (references_.size() != elements_.size()) throw refusal("'time' is not among the knowns of any unknown");
    knownReferences_ = references_;
    expand(Fmi3Call::GetAdjointDerivative, unknowns, nUnknowns, md::Fmi3ExportType::Float64, nSeed, seed);
    if (references_.size() != elements_.size()) throw refusal("'time' is not an unknown");
    logCall(Fmi3Call::GetAdjointDerivative, [&] {
      return "unknowns=" + std::to_string(nUnknowns) + " variables, knowns=" + std::to_string(nKnowns) + " variables";
    });
    // Column j of J is J e_j: one directional derivative per known element, then its dot product
    // with the seed. The same partial derivatives as the directional products, so the two agree.
    reals_.resize(references_.size());
    for (std::size_t j = 0; j < knownReferences_.size(); ++j) {
      const double one = 1.0;
      const fmi3Status status = fromInner(inner_->getDirectionalDerivative(
          references_.data(), references_.size(), &knownReferences_[j], 1, &one, reals_.data()));
      if (status != fmi3OK) return status;
      double sum = 0.0;
      for (std::size_t i = 0; i < reals_.size(); ++i) sum += seed[i] * reals_[i];
      sensitivity[j] = sum;
    }
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::getOutputDerivatives(const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 orders[],
                                              fmi3Float64 values[], size_t nValues) noexcept {
  return run(Fmi3Call::GetOutputDerivatives, false, [&] {
    const std::uint32_t maxOrder = definition_.description().coSimulation.maxOutputDerivativeOrder;
    if (maxOrder == 0) throw Error(ErrorCode::Unsupported, "not provided by this FMU (maxOutputDerivativeOrder = 0)");
    if (nvr > 0 && orders == nullptr) throw refusal("orders[] is NULL with nValueReferences = " + std::to_string(nvr));
    expand(Fmi3Call::GetOutputDerivatives, vr, nvr, md::Fmi3ExportType::Float64, nValues, values);
    for (size_t i = 0; i < nvr; ++i) {
      const md::Fmi3ExportVariable& v = *definition_.variable(vr[i]);
      if (v.causality != md::Causality::Output || v.variability != md::Variability::Continuous)
        throw refusal("'" + v.name + "' is not a continuous output (section 4.1.2)");
      if (orders[i] < 1 || static_cast<std::uint32_t>(orders[i]) > maxOrder)
        throw refusal("order " + std::to_string(orders[i]) + " for '" + v.name + "' is out of range: allowed 1 <= order <= " +
                      std::to_string(maxOrder) + " (maxOutputDerivativeOrder)");
    }
    // "At the current time of the FMU" (section 4.1.2): of the outputs a read would give now.
    const fmi3Status refreshed = refreshOutputs();
    if (refreshed != fmi3OK) return refreshed;
    std::size_t k = 0;
    for (size_t i = 0; i < nvr; ++i)
      for (const std::size_t e : definition_.variable(vr[i])->elements) values[k++] = inner_->slave().outputDerivative(e, orders[i]);
    logCall(Fmi3Call::GetOutputDerivatives, [&] {
      std::string text;
      for (size_t i = 0; i < nvr; ++i)
        text += (i > 0 ? ", " : "") + std::string("d") + std::to_string(orders[i]) + "(" + definition_.variable(vr[i])->name + ")";
      return text;
    });
    return fmi3OK;
  });
}

}  // namespace flexarm::fmu
