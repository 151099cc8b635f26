// CVODE's linear solver for the Newton matrix M = I - gamma J of the BDF corrector (a direct
// linear solver), and the two dense-matrix operations CVLS applies to form M.
// Speed only (docs/performance.md): Debian's generic GETRF/GETRS took ~55 ms of a 250 ms A3 run.
//
// The model's structure is used, not assumed: rows of M that are "position" rows x_p' = x_v
// (row e_p - gamma e_v) or identity rows (frozen states, the prescribed heave) are eliminated
// first, and the Schur complement on the remaining rows (7 of 18 for A3) is factorised by LU
// with partial pivoting. The rows are classified from each M's pattern (non-zero entries,
// exactly-1 diagonals); the classification is reused while the pattern holds. Any matrix is
// solved; it only gets faster with this shape. Results differ from a full LU by rounding.
#pragma once

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <cstddef>

namespace heavelab {

// A direct SUNLinearSolver for n x n dense matrices (the reduced LU for n = 18, Eigen's
// partial-pivoting LU otherwise). jacobianGeneration, if not null, counts the Jacobian
// evaluations: while it is unchanged, CVLS forms M from the same saved J, so the off-diagonal
// pattern cannot change and only the eliminated rows' unit diagonals are re-checked.
SUNLinearSolver makeNewtonLinearSolver(std::size_t n, SUNContext ctx,
                                       const long* jacobianGeneration = nullptr);

// Copy, scale-add-identity, zero and clone of a dense SUNMatrix as plain loops (the same
// arithmetic as SUNDIALS' dense matrix); clones get the same operations.
void installDenseMatrixOps(SUNMatrix m);

}  // namespace heavelab
