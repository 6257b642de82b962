#include "model/sundials_vector_operations.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace flexarm::model::sundials {
namespace {

sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }
realtype* data(N_Vector v) { return NV_DATA_S(v); }
// Eigen views, which vectorise what plain loops at -O2 do not.
Eigen::Map<Eigen::VectorXd> view(N_Vector v) { return {NV_DATA_S(v), static_cast<Eigen::Index>(NV_LENGTH_S(v))}; }

void linearSum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  view(z) = a * view(x) + b * view(y);
}

void constant(realtype c, N_Vector z) { std::fill(data(z), data(z) + length(z), c); }

void product(N_Vector x, N_Vector y, N_Vector z) { view(z) = view(x).cwiseProduct(view(y)); }

void quotient(N_Vector x, N_Vector y, N_Vector z) { view(z) = view(x).cwiseQuotient(view(y)); }

void scale(realtype c, N_Vector x, N_Vector z) { view(z) = c * view(x); }

void absolute(N_Vector x, N_Vector z) { view(z) = view(x).cwiseAbs(); }

void inverse(N_Vector x, N_Vector z) { view(z) = view(x).cwiseInverse(); }

void addConstant(N_Vector x, realtype b, N_Vector z) { view(z) = view(x).array() + b; }

realtype dotProduct(N_Vector x, N_Vector y) { return view(x).dot(view(y)); }

realtype maxNorm(N_Vector x) { return length(x) > 0 ? view(x).cwiseAbs().maxCoeff() : 0.0; }

realtype weightedSquareSum(N_Vector x, N_Vector w) { return view(x).cwiseProduct(view(w)).squaredNorm(); }

realtype weightedRmsNorm(N_Vector x, N_Vector w) {
  return std::sqrt(weightedSquareSum(x, w) / static_cast<realtype>(length(x)));
}

realtype minimum(N_Vector x) {
  const realtype* xd = data(x);
  return *std::min_element(xd, xd + length(x));
}

void compare(realtype c, N_Vector x, N_Vector z) {
  const realtype* xd = data(x);
  realtype* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = std::abs(xd[i]) >= c ? 1.0 : 0.0;
}

booleantype inverseTest(N_Vector x, N_Vector z) {
  const realtype* xd = data(x);
  realtype* zd = data(z);
  booleantype nonZero = SUNTRUE;
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    if (xd[i] == 0.0) nonZero = SUNFALSE;
    else zd[i] = 1.0 / xd[i];
  }
  return nonZero;
}

// z = sum_k c_k X_k (z may be X_0; when it is another X_k, element by element).
int linearCombination(int count, realtype* c, N_Vector* x, N_Vector z) {
  bool aliased = false;
  for (int k = 1; k < count; ++k) aliased = aliased || x[k] == z;
  if (aliased) {
    realtype* zd = data(z);
    for (sunindextype i = 0, n = length(z); i < n; ++i) {
      realtype sum = 0.0;
      for (int k = 0; k < count; ++k) sum += c[k] * data(x[k])[i];
      zd[i] = sum;
    }
    return 0;
  }
  view(z) = c[0] * view(x[0]);
  for (int k = 1; k < count; ++k) view(z) += c[k] * view(x[k]);
  return 0;
}

// Z_k = a_k x + Y_k (Z_k may be Y_k; when one is x, element by element).
int scaleAddMulti(int count, realtype* a, N_Vector x, N_Vector* y, N_Vector* z) {
  bool aliased = false;
  for (int k = 0; k < count; ++k) aliased = aliased || z[k] == x;
  if (aliased) {
    const realtype* xd = data(x);
    for (sunindextype i = 0, n = length(x); i < n; ++i) {
      const realtype xi = xd[i];
      for (int k = 0; k < count; ++k) data(z[k])[i] = a[k] * xi + data(y[k])[i];
    }
    return 0;
  }
  for (int k = 0; k < count; ++k) view(z[k]) = a[k] * view(x) + view(y[k]);
  return 0;
}

}  // namespace

void useCompiledVectorOperations(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linearSum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = quotient;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = addConstant;
  ops->nvdotprod = dotProduct;
  ops->nvmaxnorm = maxNorm;
  ops->nvwrmsnorm = weightedRmsNorm;
  ops->nvmin = minimum;
  ops->nvcompare = compare;
  ops->nvinvtest = inverseTest;
  ops->nvlinearcombination = linearCombination;
  ops->nvscaleaddmulti = scaleAddMulti;
  ops->nvmaxnormlocal = maxNorm;
  ops->nvminlocal = minimum;
  ops->nvinvtestlocal = inverseTest;
  ops->nvwsqrsumlocal = weightedSquareSum;
}

}  // namespace flexarm::model::sundials
