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

// table1_direct.yaml: the wall on from the linear guess, then the same secant chain (with
// OpenBLAS's AVX2 kernels; see test_shuttle_problems.cpp).
inline constexpr double kTable1DirectOptima[11] = {
    5.3070345e7, 5.3084951e7, 5.3114747e7, 5.3997591e7, 5.5008762e7, 5.6067364e7,
    5.6895322e7, 5.7291326e7, 5.7334521e7, 5.7336167e7, 5.7291176e7};

}  // namespace dcol::test
