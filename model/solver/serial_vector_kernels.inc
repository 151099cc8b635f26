// The serial N_Vector kernels, included twice by serial_vector_ops.cpp: once for the x86-64
// baseline (SSE2) and once with HEAVELAB_NV_TARGET = target("avx2"). Each kernel has one body;
// Len is either sunindextype or the constant kStateLength, so the 18-entry case unrolls. Every
// element is computed with the same operations in the same order as in SUNDIALS' serial and
// generic implementations, and "avx2" does not enable FMA: the results are bit for bit those
// of the stock N_Vector on every machine.

// z = a x + b y with the stock serial vector's special cases, each rounded as it rounds them:
// a or b = +-1 needs no multiplication (1.0 * v == v, so one loop covers all of them),
// a == b is a (x + y) and a == -b is a (x - y), which round differently from a x + b y.
// CVODE's predictor alone makes 15 calls of z = x + y per step.
template <class Len>
HEAVELAB_NV_TARGET inline void linearSumN(double a, const double* x, double b, const double* y,
                                          double* z, Len n) {
    if (a == 1.0 && b == 1.0) {
        for (sunindextype i = 0; i < n; ++i) z[i] = x[i] + y[i];
    } else if (b == 1.0) {
        for (sunindextype i = 0; i < n; ++i) z[i] = a * x[i] + y[i];
    } else if (a == 1.0 || a == -1.0 || b == -1.0) {
        for (sunindextype i = 0; i < n; ++i) z[i] = a * x[i] + b * y[i];
    } else if (a == b) {
        for (sunindextype i = 0; i < n; ++i) z[i] = a * (x[i] + y[i]);
    } else if (a == -b) {
        for (sunindextype i = 0; i < n; ++i) z[i] = a * (x[i] - y[i]);
    } else {
        for (sunindextype i = 0; i < n; ++i) z[i] = a * x[i] + b * y[i];
    }
}
HEAVELAB_NV_TARGET void linearSum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
    if (len(x) == kStateLength) linearSumN(a, at(x), b, at(y), at(z), kFixed);
    else linearSumN(a, at(x), b, at(y), at(z), len(x));
}

template <class Len>
HEAVELAB_NV_TARGET inline void scaleN(double c, const double* x, double* z, Len n) {
    for (sunindextype i = 0; i < n; ++i) z[i] = c * x[i];
}
HEAVELAB_NV_TARGET void scale(sunrealtype c, N_Vector x, N_Vector z) {
    if (len(x) == kStateLength) scaleN(c, at(x), at(z), kFixed);
    else scaleN(c, at(x), at(z), len(x));
}

HEAVELAB_NV_TARGET void constant(sunrealtype c, N_Vector z) {
    double* zp = at(z);
    for (sunindextype i = 0, n = len(z); i < n; ++i) zp[i] = c;
}
HEAVELAB_NV_TARGET void inv(N_Vector x, N_Vector z) {
    const double* xp = at(x);
    double* zp = at(z);
    for (sunindextype i = 0, n = len(x); i < n; ++i) zp[i] = 1.0 / xp[i];
}
HEAVELAB_NV_TARGET void addConst(N_Vector x, sunrealtype b, N_Vector z) {
    const double* xp = at(x);
    double* zp = at(z);
    for (sunindextype i = 0, n = len(x); i < n; ++i) zp[i] = xp[i] + b;
}
HEAVELAB_NV_TARGET void absolute(N_Vector x, N_Vector z) {
    const double* xp = at(x);
    double* zp = at(z);
    for (sunindextype i = 0, n = len(x); i < n; ++i) zp[i] = std::abs(xp[i]);
}

// sum of (x_i w_i)^2 in index order (the order of the serial N_Vector; the products vectorise,
// the additions stay a chain)
template <class Len>
HEAVELAB_NV_TARGET inline double wsqrSumN(const double* x, const double* w, Len n) {
    double s = 0.0;
    for (sunindextype i = 0; i < n; ++i) s += (x[i] * w[i]) * (x[i] * w[i]);
    return s;
}
HEAVELAB_NV_TARGET sunrealtype wsqrSum(N_Vector x, N_Vector w) {
    if (len(x) == kStateLength) return wsqrSumN(at(x), at(w), kFixed);
    return wsqrSumN(at(x), at(w), len(x));
}
HEAVELAB_NV_TARGET sunrealtype wrmsNorm(N_Vector x, N_Vector w) {
    return std::sqrt(wsqrSum(x, w) / static_cast<double>(len(x)));
}

// z = c0 x0 + c1 x1 + ...: as SUNDIALS' generic fallback, z = c0 x0 and then z = c_j x_j + z
// vector after vector (so also when z is one of the x_j), without a call and a dispatch per
// vector. CVODE uses it in the corrector and for every interpolated output.
template <class Len>
HEAVELAB_NV_TARGET inline void linearCombinationN(int nvec, const double* c, N_Vector* xs,
                                                  double* z, Len n) {
    scaleN(c[0], at(xs[0]), z, n);
    for (int j = 1; j < nvec; ++j) {
        const double cj = c[j];
        const double* xj = at(xs[j]);
        if (cj == 1.0) {  // linearSum's a == b == 1 case: 1.0 * x == x
            for (sunindextype i = 0; i < n; ++i) z[i] = xj[i] + z[i];
        } else {
            for (sunindextype i = 0; i < n; ++i) z[i] = cj * xj[i] + z[i];
        }
    }
}
HEAVELAB_NV_TARGET int linearCombination(int nvec, sunrealtype* c, N_Vector* xs, N_Vector z) {
    if (len(z) == kStateLength) linearCombinationN(nvec, c, xs, at(z), kFixed);
    else linearCombinationN(nvec, c, xs, at(z), len(z));
    return 0;
}
// z_j = a_j x + y_j, vector after vector as in the generic fallback (a z_j may be x)
HEAVELAB_NV_TARGET int scaleAddMulti(int nvec, sunrealtype* a, N_Vector x, N_Vector* ys, N_Vector* zs) {
    for (int j = 0; j < nvec; ++j) {
        if (len(x) == kStateLength) linearSumN(a[j], at(x), 1.0, at(ys[j]), at(zs[j]), kFixed);
        else linearSumN(a[j], at(x), 1.0, at(ys[j]), at(zs[j]), len(x));
    }
    return 0;
}
HEAVELAB_NV_TARGET int linearSumVectorArray(int nvec, sunrealtype a, N_Vector* xs, sunrealtype b,
                                            N_Vector* ys, N_Vector* zs) {
    for (int j = 0; j < nvec; ++j) linearSum(a, xs[j], b, ys[j], zs[j]);
    return 0;
}
HEAVELAB_NV_TARGET int scaleVectorArray(int nvec, sunrealtype* c, N_Vector* xs, N_Vector* zs) {
    for (int j = 0; j < nvec; ++j) scale(c[j], xs[j], zs[j]);
    return 0;
}

// CVODE's scalar-tolerance error weights w_i = 1 / (rtol |y_i| + atol) (its abs, scale, add,
// invert: the same arithmetic) in one pass; false when some rtol |y_i| + atol is not > 0.
template <class Len>
HEAVELAB_NV_TARGET inline bool errorWeightsN(const double* y, double* w, double rtol, double atol,
                                             Len n) {
    int bad = 0;
    for (sunindextype i = 0; i < n; ++i) {
        const double d = rtol * std::abs(y[i]) + atol;
        bad |= static_cast<int>(!(d > 0.0));
        w[i] = 1.0 / d;
    }
    return bad == 0;
}
HEAVELAB_NV_TARGET bool errorWeights(N_Vector y, N_Vector w, double rtol, double atol) {
    if (len(y) == kStateLength) return errorWeightsN(at(y), at(w), rtol, atol, kFixed);
    return errorWeightsN(at(y), at(w), rtol, atol, len(y));
}

void install(N_Vector v) {
    v->ops->nvlinearsum = linearSum;
    v->ops->nvscale = scale;
    v->ops->nvconst = constant;
    v->ops->nvinv = inv;
    v->ops->nvaddconst = addConst;
    v->ops->nvabs = absolute;
    v->ops->nvwrmsnorm = wrmsNorm;
    v->ops->nvwsqrsumlocal = wsqrSum;
    v->ops->nvlinearcombination = linearCombination;
    v->ops->nvscaleaddmulti = scaleAddMulti;
    v->ops->nvlinearsumvectorarray = linearSumVectorArray;
    v->ops->nvscalevectorarray = scaleVectorArray;
}
