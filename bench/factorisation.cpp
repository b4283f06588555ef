// The tangent of a solve-stage model factorised by each SuiteSparse route: what the solve stage
// uses (UMFPACK through the LinearSolver interface: METIS, symmetric strategy), UMFPACK with
// its defaults, CHOLMOD alone on the same matrix (simplicial LDL', the matrix being symmetric
// indefinite), and CHOLMOD's supernodal Cholesky of the displacement block alone (SPD; not the
// same system: the passive block, the lower bound of what a Cholesky-based route could cost),
// the stage's, the other orderings' and that Cholesky's with the time of one solve on their factors.
//
// usage: bench_factorisation --model model.vtu --landmarks landmarks.json --scenario S.yaml
//        [--repeats 3] [--json out.json]
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "mechanics/assembly/mechanics_problem.h"
#include "mechanics/solver/linear_solver.h"
#include "simulation/solve_case.h"
#include "solve_case_args.h"
#include "sparse_block.h"

using namespace pneuma;
using namespace pneuma::mechanics;
using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

template <class F>
std::vector<double> timed(int repeats, F&& f) {
  std::vector<double> out;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    if (!f()) throw std::runtime_error("factorisation failed");
    out.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const auto args = bench::parse_solve_case_args(argc, argv, {"--repeats"}, "bench_factorisation --model M --landmarks L --scenario S [--repeats N] [--json F]");
  if (!args) return 2;
  const std::string json_out = args->json_out;
  const int repeats = args->extra.count("--repeats") ? std::stoi(args->extra.at("--repeats")) : 3;
  try {
    auto input = simulation::read_solve_case(args->model, args->landmarks, args->scenario);
    const simulation::Scenario& sc = input.scenario;
    MechanicsProblem pb(std::move(input.built.fe));
    MechanicsState s = pb.initial_state();
    Eigen::VectorXd R(pb.unknowns());
    Sparse K;
    // at rest, fully activated, one time step after the rest state (a porous model's pressure rows
    // need the step: its Darcy flow): the pattern and scale of every iteration
    const MechanicsState rest = s;
    const StepTime when(sc.time.end_time, std::min(sc.time.initial_step, sc.time.max_step), &rest);
    pb.assemble(s, when, R, &K);
    std::cerr << fmt::format("{} unknowns ({} pressure), {} nonzeros\n", pb.unknowns(), pb.pressure_nodes(), K.nonZeros());
    nlohmann::json out = {{"unknowns", pb.unknowns()}, {"pressure_unknowns", pb.pressure_nodes()}, {"nonzeros", K.nonZeros()}, {"repeats", repeats}};

    // the assembly of that tangent (with its residual) and of the residual alone, as Newton does
    out["assembly_tangent_s"] = median(timed(repeats, [&] { return pb.assemble(s, when, R, &K).valid; }));
    out["assembly_residual_only_s"] = median(timed(repeats, [&] { return pb.assemble(s, when, R, nullptr).valid; }));
    std::cerr << fmt::format("assembly: tangent and residual {:.3f} s, residual alone {:.3f} s\n", out["assembly_tangent_s"].get<double>(),
                             out["assembly_residual_only_s"].get<double>());

    // 0. the stage's UMFPACK settings with the C library's allocator (4 KiB pages, every block
    // freed to the system): before the stage's solver is made, which gives SuiteSparse the
    // stage's allocator (suitesparse_allocator.h: large blocks kept for reuse, in huge pages)
    if (!(pb.symmetric() && !pb.has_pressure())) {
      Eigen::UmfPackLU<Sparse> small_pages;
      set_stage_umfpack_control(small_pages.umfpackControl().data());
      small_pages.analyzePattern(K);
      const auto t_small = timed(repeats, [&] { small_pages.factorize(K); return small_pages.info() == Eigen::Success; });
      out["stage_umfpack_with_the_c_allocator_s"] = median(t_small);
    }

    // 1. what the solve stage does (from here on SuiteSparse uses the stage's allocator)
    auto stage = make_linear_solver(sc.linear, pb.symmetric() && !pb.has_pressure());
    stage->factorise(K);  // symbolic analysis once, as in a solve
    const auto t_stage = timed(repeats, [&] { return stage->factorise(K); });
    out["stage_" + stage->name() + "_s"] = median(t_stage);
    // one solve on those factors: what a GMRES iteration of KrylovReuseSolver costs, beside the
    // product with the tangent
    out["stage_solve_s"] = median(timed(repeats, [&] { return stage->solve(-R).allFinite(); }));

    // 1b. the same strategy with the other orderings UMFPACK offers: fill (LU entries), factorisation, one solve
    const std::vector<std::pair<std::string, double>> orderings{
        {"metis", UMFPACK_ORDERING_METIS}, {"amd", UMFPACK_ORDERING_AMD}, {"cholmod", UMFPACK_ORDERING_CHOLMOD}, {"best", UMFPACK_ORDERING_BEST}};
    if (!(pb.symmetric() && !pb.has_pressure()))
      for (const auto& [name, ordering] : orderings) {
        Eigen::UmfPackLU<Sparse> lu;
        set_stage_umfpack_control(lu.umfpackControl().data());
        lu.umfpackControl()[UMFPACK_ORDERING] = ordering;
        lu.analyzePattern(K);
        out["umfpack_symmetric_" + name + "_s"] = median(timed(repeats, [&] { lu.factorize(K); return lu.info() == Eigen::Success; }));
        const Eigen::VectorXd rhs = -R;
        out["umfpack_symmetric_" + name + "_solve_s"] = median(timed(repeats, [&] { return Eigen::VectorXd(lu.solve(rhs)).allFinite(); }));
        // the factors' entries: UMFPACK reports them in its info array after the numeric factorisation
        double info[UMFPACK_INFO];
        void* symbolic = nullptr;
        void* numeric = nullptr;
        double control[UMFPACK_CONTROL];
        umfpack_di_defaults(control);
        set_stage_umfpack_control(control);
        control[UMFPACK_ORDERING] = ordering;
        umfpack_di_symbolic(static_cast<int>(K.rows()), static_cast<int>(K.cols()), K.outerIndexPtr(), K.innerIndexPtr(), K.valuePtr(), &symbolic, control, info);
        umfpack_di_numeric(K.outerIndexPtr(), K.innerIndexPtr(), K.valuePtr(), symbolic, &numeric, control, info);
        out["umfpack_symmetric_" + name + "_lu_entries"] = info[UMFPACK_LNZ] + info[UMFPACK_UNZ];
        std::cerr << fmt::format("umfpack symmetric, {} ordering: {:.3g} LU entries, factorisation {:.2f} s, solve {:.3f} s\n", name,
                                 info[UMFPACK_LNZ] + info[UMFPACK_UNZ], out["umfpack_symmetric_" + name + "_s"].get<double>(),
                                 out["umfpack_symmetric_" + name + "_solve_s"].get<double>());
        umfpack_di_free_numeric(&numeric);
        umfpack_di_free_symbolic(&symbolic);
      }

    // 2. UMFPACK with its default ordering and strategy (the stage uses METIS, symmetric)
    Eigen::UmfPackLU<Sparse> umf;
    umf.analyzePattern(K);
    const auto t_umf = timed(repeats, [&] { umf.factorize(K); return umf.info() == Eigen::Success; });
    out["umfpack_defaults_s"] = median(t_umf);

    // 3. CHOLMOD alone on the same (symmetric) matrix: LDL'
    if (pb.symmetric()) {
      Eigen::CholmodSimplicialLDLT<Sparse, Eigen::Lower> ldlt;
      ldlt.analyzePattern(K);
      const auto t_ldlt = timed(repeats, [&] { ldlt.factorize(K); return ldlt.info() == Eigen::Success; });
      out["cholmod_simplicial_ldlt_s"] = median(t_ldlt);
    }

    // 4. CHOLMOD supernodal Cholesky of the displacement block, passive (t = 0: no
    // activation; with it the block is indefinite, the isochoric active stress being held by
    // the pressure)
    Sparse K0;
    pb.assemble(s, StepTime(0, when.dt, &rest), R, &K0);
    std::vector<int> u_index(static_cast<std::size_t>(pb.unknowns()), -1);
    int n_u = 0;
    for (int i = 0; i < pb.unknowns(); ++i)
      if (pb.is_displacement()[static_cast<std::size_t>(i)]) u_index[static_cast<std::size_t>(i)] = n_u++;
    const Sparse Kuu = bench::sparse_block(K0, u_index, n_u, u_index, n_u);
    Eigen::CholmodSupernodalLLT<Sparse, Eigen::Lower> llt;
    llt.analyzePattern(Kuu);
    const auto t_llt = timed(repeats, [&] { llt.factorize(Kuu); return llt.info() == Eigen::Success; });
    out["cholmod_supernodal_llt_displacement_block_s"] = median(t_llt);
    out["displacement_unknowns"] = n_u;
    // one solve on those factors: what each application of a block preconditioner built on them
    // would cost, against stage_solve_s on the whole system
    const Eigen::VectorXd rhs_u = Eigen::VectorXd::Ones(n_u);
    out["cholmod_supernodal_llt_displacement_block_solve_s"] = median(timed(repeats, [&] { return Eigen::VectorXd(llt.solve(rhs_u)).allFinite(); }));

    const double base = out["stage_" + stage->name() + "_s"].get<double>();
    for (auto& [k, v] : out.items())
      if (k.size() > 2 && k.substr(k.size() - 2) == "_s") std::cout << fmt::format("{:48s} median {:7.3f} s  ratio to the stage {:5.2f}\n", k, v.get<double>(), v.get<double>() / base);
    if (!json_out.empty()) std::ofstream(json_out) << out.dump(1) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "bench_factorisation: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
