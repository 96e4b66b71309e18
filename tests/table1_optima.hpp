// The optima of Table 1's family (minimum energy at t_f = 100 s, the wall on, 24 grid points) along
// the two shipped routes, per member in the order of kTable1InitialQ3: the regression references
// of the tests of table1.yaml (the CLI) and of table1_direct.yaml's route (the library).
#pragma once

namespace dcol::test {

// table1.yaml: the first member by continuation (energy without the wall, then with it), the
// others from secants at the wall stage.
inline constexpr double kTable1ContinuationOptima[11] = {
    4.1317257e7, 4.1330135e7, 4.1355781e7, 4.1962288e7, 4.2422578e7, 4.2765182e7,
    4.2992075e7, 4.3104722e7, 4.3118421e7, 4.3119090e7, 4.3106076e7};

// table1_direct.yaml: the wall on from the linear guess, then the same secant chain (with Ipopt
// on OpenBLAS's AVX2, AVX or SSE3 kernels or on reference BLAS; see test_shuttle_problems.cpp).
inline constexpr double kTable1DirectOptima[11] = {
    5.2835953e7, 5.2850446e7, 5.2879860e7, 5.3724262e7, 5.4596437e7, 5.5564804e7,
    5.6562734e7, 5.7448851e7, 5.7732201e7, 5.7795780e7, 5.7291176e7};

}  // namespace dcol::test
