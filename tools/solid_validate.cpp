/// \file solid_validate.cpp
/// Validation driver for the solid solver (not a test): the Gray, Monaghan & Swift (2001)
/// oscillating plate and the Turek & Hron (2006) CSM3 cantilever under gravity. Prints a summary
/// and writes the tip series as CSV. Usage:
///   floesph_solid_validate plate [--layers N] [--vf X] [--periods P] [options]
///   floesph_solid_validate csm3  [--layers N] [--time T] [--reference FILE] [options]
///   floesph_solid_validate freebeam [--layers N] [--vf X] [--periods P] [options]
/// (freebeam: the plate's free part alone, unclamped, started in its first free–free mode, to
/// separate the clamp's effect from the beam's)
/// options: --alpha A --beta B --xsph E --kappa K --pwave --dtfactor C --out FILE.csv
///          --nu NU (plate, freebeam) --epsilon E --hourglass G --z19 --adjoint --tl --gradient
///          sfdi|kernel|corrected --modes
///          --dump FILE.csv

#include "solid/PlateBuilder.hpp"
#include "solid/SolidSolver.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace floe;

namespace {

struct Options {
    std::string caseName;
    int layers = 4;
    Real vf = 0.01;
    Real periods = 5.0;
    Real time = 3.0;
    std::string out;
    std::string reference;
    std::string dump;   ///< final particle state (x, y, X, Y, σ_xx, σ_yy, σ_xy) as CSV
    bool modes = false; ///< linear eigen-analysis instead of a time run
    Real nu = 0.3975;   ///< Poisson ratio of the plate and the free beam (Gray et al.: 0.3975)
    SolidParameters par;
};

Options parse(int argc, char** argv) {
    if (argc < 2) throw InputError("usage: floesph_solid_validate plate|csm3 [options]");
    Options o;
    o.caseName = argv[1];
    for (int k = 2; k < argc; ++k) {
        const std::string a = argv[k];
        auto value = [&]() -> std::string {
            if (k + 1 >= argc) throw InputError("option " + a + " needs a value");
            return argv[++k];
        };
        if (a == "--layers")
            o.layers = std::stoi(value());
        else if (a == "--vf")
            o.vf = std::stod(value());
        else if (a == "--periods")
            o.periods = std::stod(value());
        else if (a == "--time")
            o.time = std::stod(value());
        else if (a == "--out")
            o.out = value();
        else if (a == "--reference")
            o.reference = value();
        else if (a == "--alpha")
            o.par.alpha = std::stod(value());
        else if (a == "--beta")
            o.par.beta = std::stod(value());
        else if (a == "--xsph")
            o.par.xsph = std::stod(value());
        else if (a == "--kappa")
            o.par.kappa = std::stod(value());
        else if (a == "--nu")
            o.nu = std::stod(value());
        else if (a == "--dtfactor")
            o.par.dtFactor = std::stod(value());
        else if (a == "--epsilon")
            o.par.artificialStressEpsilon = std::stod(value());
        else if (a == "--pwave")
            o.par.soundSpeed = SoundSpeed::PWave;
        else if (a == "--gradient") {
            const std::string g = value();
            if (g == "sfdi")
                o.par.velocityGradient = VelocityGradient::Sfdi;
            else if (g == "kernel")
                o.par.velocityGradient = VelocityGradient::Kernel;
            else if (g == "corrected")
                o.par.velocityGradient = VelocityGradient::KernelCorrected;
            else
                throw InputError("--gradient must be sfdi, kernel or corrected");
        } else if (a == "--dump")
            o.dump = value();
        else if (a == "--modes")
            o.modes = true;
        else if (a == "--hourglass")
            o.par.hourglassStiffness = std::stod(value());
        else if (a == "--z19")
            o.par.momentumForm = MomentumForm::Z19;
        else if (a == "--tl")
            o.par.momentumForm = MomentumForm::TotalLagrangian;
        else if (a == "--adjoint")
            o.par.momentumForm = MomentumForm::SfdiAdjoint;
        else
            throw InputError("unknown option " + a);
    }
    return o;
}

Vec meanOf(const Field<Vec>& f, const Field<Index>& idx) {
    Vec s = Vec::Zero();
    for (Index i : idx)
        s += f[i];
    return s / static_cast<Real>(idx.size());
}

struct Sample {
    Real t, ux, uy, vy, ke, ee, pe;
};

// Times where y − level crosses zero upwards, linearly interpolated.
std::vector<Real> upCrossings(const std::vector<Real>& t, const std::vector<Real>& y, Real level) {
    std::vector<Real> c;
    for (std::size_t k = 1; k < y.size(); ++k) {
        const Real a = y[k - 1] - level, b = y[k] - level;
        if (a < 0.0 && b >= 0.0) c.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-a) / (b - a));
    }
    return c;
}

Real meanPeriod(const std::vector<Real>& c) {
    if (c.size() < 2) return NAN;
    return (c.back() - c.front()) / static_cast<Real>(c.size() - 1);
}

// Same for downward crossings (the plate starts moving up from zero, so the first full cycle is
// measured between downward crossings as well, and both are averaged).
std::vector<Real> downCrossings(const std::vector<Real>& t, const std::vector<Real>& y,
                                Real level) {
    std::vector<Real> neg(y.size());
    for (std::size_t k = 0; k < y.size(); ++k)
        neg[k] = -y[k];
    return upCrossings(t, neg, -level);
}

struct Run {
    std::vector<Sample> samples;
    double wall = 0;
    long long steps = 0;
    std::size_t particles = 0;
    Real dt = 0;
};

Run simulate(SolidSolver& s, const Field<Index>& tip, Real tEnd, const std::string& out,
             const std::string& dump = {}) {
    Run run;
    run.particles = s.particles().size();
    run.dt = s.stableTimeStep();
    const Real dt = run.dt;
    const long long nSteps = static_cast<long long>(std::ceil(tEnd / dt));
    const Vec tip0 = meanOf(s.particles().initialPosition, tip);
    auto sample = [&] {
        const Vec u = meanOf(s.particles().position, tip) - tip0;
        const Vec v = meanOf(s.particles().velocity, tip);
        run.samples.push_back({s.time(), u[0], u[kUp], v[kUp], s.kineticEnergy(), s.elasticEnergy(),
                               s.gravityPotentialEnergy()});
    };
    const auto t0 = std::chrono::steady_clock::now();
    sample();
    const long long every = std::max<long long>(1, static_cast<long long>(1e-3 / dt));
    for (long long n = 1; n <= nSteps; ++n) {
        s.step(dt);
        if (n % every == 0 || n == nSteps) sample();
    }
    run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.steps = nSteps;
    if (!dump.empty()) {
        std::ofstream f(dump);
        f << "x,y,x0,y0,sxx,syy,sxy,clamped\n";
        f.precision(10);
        const SolidParticles& q = s.particles();
        for (std::size_t i = 0; i < q.size(); ++i)
            f << q.position[i][0] << ',' << q.position[i][kUp] << ',' << q.initialPosition[i][0]
              << ',' << q.initialPosition[i][kUp] << ',' << q.stress[i](0, 0) << ','
              << q.stress[i](kUp, kUp) << ',' << q.stress[i](0, kUp) << ',' << int(q.clamped[i])
              << '\n';
    }
    if (!out.empty()) {
        std::ofstream f(out);
        f << "t,tip_ux,tip_uy,tip_vy,kinetic,elastic,gravity_potential\n";
        f.precision(10);
        for (const Sample& x : run.samples)
            f << x.t << ',' << x.ux << ',' << x.uy << ',' << x.vy << ',' << x.ke << ',' << x.ee
              << ',' << x.pe << '\n';
    }
    return run;
}

void printCommon(const Run& r, const Options& o, Real h) {
    std::printf("particles %zu, layers %d, dx %.5g m, h %.5g m, dt %.4g s, steps %lld, wall %.1f s "
                "(%.2f us/particle-step)\n",
                r.particles, o.layers, 0.02 / o.layers, h, r.dt, r.steps, r.wall,
                1e6 * r.wall / (static_cast<double>(r.steps) * static_cast<double>(r.particles)));
    std::printf("alpha %.3g beta %.3g xsph %.3g kappa %.3g eps %.3g sound %s dtFactor %.3g\n",
                o.par.alpha, o.par.beta, o.par.xsph, o.par.kappa, o.par.artificialStressEpsilon,
                o.par.soundSpeed == SoundSpeed::PWave ? "pwave" : "bulk", o.par.dtFactor);
    const char* gradients[] = {"sfdi", "kernel", "corrected"};
    std::printf("momentum form %s, velocity gradient %s\n",
                o.par.momentumForm == MomentumForm::SfdiAdjoint       ? "sfdi-adjoint"
                : o.par.momentumForm == MomentumForm::TotalLagrangian ? "total-lagrangian"
                                                                      : "z19",
                gradients[static_cast<int>(o.par.velocityGradient)]);
}

// Linearised semi-discrete operator about the undeformed lattice (no viscosity, no artificial
// stress, no time stepping): a displacement field u gives L_i = ∇u_i by the chosen gradient,
// σ_i = C:sym(L_i) (plane-strain Hooke, as HookeJaumann), and the momentum form gives
// a_i = −(K u)_i. The eigenvalues ω² of K on the free DOFs are the exact small-amplitude
// frequencies of the spatial discretisation, so this separates the operator from the
// integrator, the viscosity and the nonlinearity.
struct LinearOperator {
    const SolidParticles& p;
    const ElasticMaterial& m;
    const SolidParameters& par;
    WendlandC2 kernel;
    NeighbourList list;
    SfdiGradient sfdi;

    LinearOperator(const SolidParticles& particles, const ElasticMaterial& material,
                   const SolidParameters& parameters, Real dx)
        : p(particles), m(material), par(parameters), kernel(parameters.kappa * dx) {
        CellGrid grid;
        grid.build(p.position, kernel.support());
        list.buildSelf(p.position, grid, kernel.support());
    }

    Mat gradient(std::size_t i, const Field<Vec>& u) const {
        if (par.velocityGradient == VelocityGradient::Sfdi)
            return sfdi.gradient(i, p.position, u, list.of(i), kernel);
        Mat B = Mat::Zero(), A = Mat::Zero();
        for (Index j : list.of(i)) {
            const Vec rij = p.position[i] - p.position[j];
            const Vec gW = kernel.gradW(rij, rij.norm());
            const Real Vj = p.volume(j);
            B.noalias() -= Vj * (u[i] - u[j]) * gW.transpose();
            A.noalias() -= Vj * rij * gW.transpose();
        }
        if (par.velocityGradient == VelocityGradient::Kernel) return B;
        Mat Ainv;
        sfdi.invert(A, Ainv);
        return B * Ainv;
    }

    // Acceleration field of the displacement u.
    Field<Vec> apply(const Field<Vec>& u) const {
        const std::size_t n = p.size();
        const Real G = m.shearModulus(), lambda = m.bulkModulus() - 2.0 * G / 3.0;
        Field<Mat> sigma(n), Minv(n);
        for (std::size_t i = 0; i < n; ++i) {
            const Mat L = gradient(i, u);
            const Mat D = 0.5 * (L + L.transpose());
            sigma[i] = lambda * D.trace() * Mat::Identity() + 2.0 * G * D;
            if (par.momentumForm != MomentumForm::Z19) // both adjoint forms, at the reference
                sfdi.invert(SfdiGradient::momentMatrix(i, p.position, list.of(i), kernel), Minv[i]);
        }
        Field<Vec> a(n, Vec::Zero());
        for (std::size_t i = 0; i < n; ++i) {
            for (Index j : list.of(i)) {
                const Vec rij = p.position[i] - p.position[j];
                const Real r2 = rij.squaredNorm(), r = std::sqrt(r2);
                if (par.momentumForm == MomentumForm::Z19) {
                    const Real ri = p.density[i], rj = p.density[j];
                    a[i] += p.mass[j] * (sigma[i] / (ri * ri) + sigma[j] / (rj * rj)) *
                            kernel.gradW(rij, r);
                } else if (r2 > 0.0) {
                    const Real w = kernel.W(r) / r2;
                    const Vec gij = -w * (Minv[i] * rij), gji = w * (Minv[j] * rij);
                    a[i] += (p.volume(i) * (sigma[i] * gij) - p.volume(j) * (sigma[j] * gji)) /
                            p.mass[i];
                }
            }
        }
        return a;
    }
};

// Eigen-frequencies of the linearised operator nearest the bending mode `shape` (a
// displacement field); prints the best-matching mode's period and overlap.
void printModes(const SolidParticles& p, const ElasticMaterial& m, const SolidParameters& par,
                Real dx, const Field<Vec>& shape, Real Ttheory) {
    const auto t0 = std::chrono::steady_clock::now();
    const LinearOperator op(p, m, par, dx);
    std::vector<std::size_t> freeIdx;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!p.clamped[i]) freeIdx.push_back(i);
    const int nf = static_cast<int>(freeIdx.size()) * kDim;
    Eigen::MatrixXd K(nf, nf);
    Field<Vec> u(p.size(), Vec::Zero());
    for (int c = 0; c < nf; ++c) {
        const std::size_t i = freeIdx[static_cast<std::size_t>(c / kDim)];
        u[i][c % kDim] = 1.0;
        const Field<Vec> a = op.apply(u);
        u[i][c % kDim] = 0.0;
        for (int r = 0; r < nf; ++r)
            K(r, c) = -a[freeIdx[static_cast<std::size_t>(r / kDim)]][r % kDim];
    }
    Eigen::VectorXd phi(nf);
    for (int r = 0; r < nf; ++r)
        phi[r] = shape[freeIdx[static_cast<std::size_t>(r / kDim)]][r % kDim];
    phi.normalize();
    // Scale for "zero" below: the largest |λ| would do; the mean diagonal is cheaper.
    const Real rq = K.diagonal().cwiseAbs().mean();
    Eigen::EigenSolver<Eigen::MatrixXd> es(K);
    Real bestOverlap = -1, bestW2 = 0, bestIm = 0;
    int unstable = 0;
    Real maxIm = 0.0;
    for (int k = 0; k < nf; ++k) {
        const auto lam = es.eigenvalues()[k];
        if (lam.real() < -1e-6 * std::abs(rq) || std::abs(lam.imag()) > 1e-6 * std::abs(rq))
            ++unstable;
        maxIm = std::max(maxIm, std::abs(lam.imag()));
        const Eigen::VectorXd v = es.eigenvectors().col(k).real().normalized();
        const Real ov = std::abs(v.dot(phi));
        if (ov > bestOverlap) {
            bestOverlap = ov;
            bestW2 = lam.real();
            bestIm = lam.imag();
        }
    }
    const Real wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("linear modes: %d free DOFs (%.1f s); best match |<v,phi>| = %.4f, omega^2 = %.5g "
                "(imag %.3g), period %.5f s, ratio %.4f\n",
                nf, wall, bestOverlap, bestW2, bestIm, 2 * std::numbers::pi / std::sqrt(bestW2),
                2 * std::numbers::pi / std::sqrt(bestW2) / Ttheory);
    std::printf("eigenvalues with Re<0 or Im!=0 (growing modes): %d (max |Im| %.3g)\n", unstable,
                maxIm);
}

int runPlate(const Options& o) {
    // Gray, Monaghan & Swift (2001) / reference README: L = 0.2 m free, H = 0.02 m, clamp 0.06 m.
    const Real L = 0.2, H = 0.02, clampLength = 0.06, kL = 1.875104;
    const ElasticMaterial m(2.0e6, o.nu, 1000.0);
    const Real dx = H / o.layers;
    Vec lo = Vec::Zero(), hi = Vec::Zero();
    lo[0] = -clampLength;
    hi[0] = L;
    lo[1] = -H / 2;
    hi[1] = H / 2;
    SolidParticles p = PlateBuilder::rectangle(lo, hi, dx, m.referenceDensity());
    Box clamp{lo, hi};
    clamp.hi[0] = 0.0;
    PlateBuilder::clamp(p, clamp);
    Box end{lo, hi};
    end.lo[0] = L - dx;
    const Field<Index> tip = PlateBuilder::select(p, end);
    for (std::size_t i = 0; i < p.size(); ++i)
        p.velocity[i][1] =
            grayCantileverVelocity(p.position[i][0], L, kL, o.vf, m.bulkSoundSpeed());
    const Real k = kL / L;
    const Real omega =
        std::sqrt(m.youngsModulus() * H * H * std::pow(k, 4) /
                  (12.0 * m.referenceDensity() * (1 - std::pow(m.poissonRatio(), 2))));
    const Real T = 2 * std::numbers::pi / omega;
    if (o.modes) {
        Field<Vec> shape(p.size(), Vec::Zero());
        // Euler–Bernoulli displacement of the mode: u_y = φ(x), u_x = −y φ'(x) (plane sections).
        const Real d = 1e-6;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Real x = p.position[i][0];
            shape[i][1] = grayCantileverVelocity(x, L, kL, 1.0, 1.0);
            if (x > d)
                shape[i][0] = -p.position[i][1] *
                              (grayCantileverVelocity(x + d, L, kL, 1.0, 1.0) -
                               grayCantileverVelocity(x - d, L, kL, 1.0, 1.0)) /
                              (2 * d);
        }
        std::printf("== oscillating plate, linear modes, layers %d\n", o.layers);
        printCommon(Run{}, o, o.par.kappa * dx);
        printModes(p, m, o.par, dx, shape, T);
        return 0;
    }
    SolidSolver s(std::move(p), m, dx, o.par);
    const Run r = simulate(s, tip, o.periods * T, o.out, o.dump);

    std::vector<Real> t, uy;
    for (const Sample& x : r.samples) {
        t.push_back(x.t);
        uy.push_back(x.uy);
    }
    const auto up = upCrossings(t, uy, 0.0), down = downCrossings(t, uy, 0.0);
    const Real Tup = meanPeriod(up), Tdown = meanPeriod(down);
    const Real Tnum = std::isnan(Tup) ? Tdown : (std::isnan(Tdown) ? Tup : 0.5 * (Tup + Tdown));
    Real firstMax = 0.0, lastMax = 0.0;
    for (const Sample& x : r.samples) {
        if (x.t <= Tnum) firstMax = std::max(firstMax, x.uy);
        if (x.t >= r.samples.back().t - Tnum) lastMax = std::max(lastMax, x.uy);
    }
    const Real E0 = r.samples.front().ke + r.samples.front().ee;
    const Real E1 = r.samples.back().ke + r.samples.back().ee;
    std::printf("== oscillating plate, V_f = %.3g, %.2f analytic periods\n", o.vf, o.periods);
    printCommon(r, o, s.smoothingLength());
    std::printf("period: measured %.4f s (up %.4f, down %.4f; %zu+%zu crossings), plate theory "
                "%.4f s, ratio %.4f\n",
                Tnum, Tup, Tdown, up.size(), down.size(), T, Tnum / T);
    std::printf("tip amplitude: first cycle %.5f m, last cycle %.5f m, linear v0/omega %.5f m\n",
                firstMax, lastMax, o.vf * m.bulkSoundSpeed() / omega);
    std::printf("energy: initial %.6g J/m, final %.6g J/m, drift %+.3f %%\n", E0, E1,
                100.0 * (E1 - E0) / E0);
    return 0;
}

int runFreeBeam(const Options& o) {
    // Free–free beam L = 0.2 m, H = 0.02 m, the plate's material; first mode
    // φ(x) = cosh βx + cos βx − σ(sinh βx + sin βx), βL = 4.730041,
    // σ = (cosh βL − cos βL)/(sinh βL − sin βL); ω² = E' I β⁴/(ρ A), E' = E/(1 − ν²).
    const Real L = 0.2, H = 0.02, bL = 4.730041;
    const ElasticMaterial m(2.0e6, o.nu, 1000.0);
    const Real dx = H / o.layers;
    Vec lo = Vec::Zero(), hi = Vec::Zero();
    hi[0] = L;
    lo[1] = -H / 2;
    hi[1] = H / 2;
    SolidParticles p = PlateBuilder::rectangle(lo, hi, dx, m.referenceDensity());
    Box end{lo, hi};
    end.lo[0] = L - dx;
    const Field<Index> tip = PlateBuilder::select(p, end);
    const Real b = bL / L;
    const Real sg = (std::cosh(bL) - std::cos(bL)) / (std::sinh(bL) - std::sin(bL));
    const Real phiEnd = std::cosh(bL) + std::cos(bL) - sg * (std::sinh(bL) + std::sin(bL));
    const Real vEnd = o.vf * m.bulkSoundSpeed();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Real x = p.position[i][0];
        p.velocity[i][1] =
            vEnd *
            (std::cosh(b * x) + std::cos(b * x) - sg * (std::sinh(b * x) + std::sin(b * x))) /
            phiEnd;
    }
    const Real Ep = m.youngsModulus() / (1.0 - std::pow(m.poissonRatio(), 2));
    const Real omega = std::sqrt(Ep * H * H / 12.0 * std::pow(b, 4) / m.referenceDensity());
    const Real T = 2 * std::numbers::pi / omega;
    if (o.modes) {
        std::printf("== free-free beam, linear modes, layers %d\n", o.layers);
        printCommon(Run{}, o, o.par.kappa * dx);
        printModes(p, m, o.par, dx, p.velocity, T);
        return 0;
    }
    SolidSolver s(std::move(p), m, dx, o.par);
    const Run r = simulate(s, tip, o.periods * T, o.out);
    std::vector<Real> t, vy;
    for (const Sample& x : r.samples) {
        t.push_back(x.t);
        vy.push_back(x.vy);
    }
    // The end velocity oscillates about zero (the mode carries no momentum).
    const auto up = upCrossings(t, vy, 0.0), down = downCrossings(t, vy, 0.0);
    const Real Tnum = 0.5 * (meanPeriod(up) + meanPeriod(down));
    const Real E0 = r.samples.front().ke + r.samples.front().ee;
    const Real E1 = r.samples.back().ke + r.samples.back().ee;
    std::printf("== free-free beam, end speed %.3g m/s, %.2f analytic periods\n", vEnd, o.periods);
    printCommon(r, o, s.smoothingLength());
    std::printf("period (end velocity crossings): measured %.5f s, Euler-Bernoulli %.5f s, "
                "ratio %.4f\n",
                Tnum, T, Tnum / T);
    std::printf("energy: initial %.6g J/m, final %.6g J/m, drift %+.3f %%\n", E0, E1,
                100.0 * (E1 - E0) / E0);
    return 0;
}

int runCsm3(const Options& o) {
    // Turek & Hron (2006) CSM3: beam 0.35 × 0.02 m, E = 1.4 MPa, ν = 0.4, ρ = 1000, g = 2 m/s²
    // down. The cylinder it is attached to is replaced by a clamp of 4 particle layers to the left
    // of x = 0 (wider than the kernel support 2h = 2.6 dx, so no free particle sees its far end).
    const Real L = 0.35, H = 0.02;
    const ElasticMaterial m(1.4e6, 0.4, 1000.0);
    const Real dx = H / o.layers;
    Vec lo = Vec::Zero(), hi = Vec::Zero();
    lo[0] = -4 * dx;
    hi[0] = L;
    lo[1] = -H / 2;
    hi[1] = H / 2;
    SolidParticles p = PlateBuilder::rectangle(lo, hi, dx, m.referenceDensity());
    Box clamp{lo, hi};
    clamp.hi[0] = 0.0;
    PlateBuilder::clamp(p, clamp);
    Box end{lo, hi};
    end.lo[0] = L - dx;
    const Field<Index> tip = PlateBuilder::select(p, end); // mean of the end column ≈ point A
    SolidParameters par = o.par;
    par.gravity[kUp] = -2.0;
    SolidSolver s(std::move(p), m, dx, par);
    const Run r = simulate(s, tip, o.time, o.out);

    auto stats = [](const std::vector<Real>& t, const std::vector<Real>& y, Real tEnd,
                    const char* label) {
        Real ymin = 1e30, hiv = -1e30;
        std::vector<Real> tt, yy;
        for (std::size_t k = 0; k < t.size() && t[k] <= tEnd + 1e-12; ++k) {
            ymin = std::min(ymin, y[k]);
            hiv = std::max(hiv, y[k]);
            tt.push_back(t[k]);
            yy.push_back(y[k]);
        }
        const Real mean = 0.5 * (ymin + hiv), amp = 0.5 * (hiv - ymin);
        const auto c = downCrossings(tt, yy, mean);
        const Real T = meanPeriod(c);
        std::printf(
            "%s: Uy mean %.2f mm, amplitude %.2f mm (min %.2f, max %.2f), frequency %.4f Hz "
            "(%zu crossings) over 0..%.2f s\n",
            label, 1e3 * mean, 1e3 * amp, 1e3 * ymin, 1e3 * hiv, 1.0 / T, c.size(), tEnd);
    };
    std::vector<Real> t, uy;
    for (const Sample& x : r.samples) {
        t.push_back(x.t);
        uy.push_back(x.uy);
    }
    std::printf("== Turek-Hron CSM3, %.2f s\n", o.time);
    printCommon(r, o, s.smoothingLength());
    stats(t, uy, o.time, "SPH      ");
    if (!o.reference.empty()) {
        std::ifstream f(o.reference);
        if (!f) throw InputError("cannot open reference file " + o.reference);
        std::string line;
        std::getline(f, line); // header
        std::vector<Real> rt, ry;
        while (std::getline(f, line)) {
            std::stringstream ss(line);
            std::string a, b, c;
            std::getline(ss, a, ',');
            std::getline(ss, b, ',');
            std::getline(ss, c, ',');
            rt.push_back(std::stod(a));
            ry.push_back(std::stod(c));
        }
        stats(rt, ry, o.time, "reference");
    }
    const Sample& a = r.samples.front();
    const Sample& b = r.samples.back();
    const Real E0 = a.ke + a.ee + a.pe, E1 = b.ke + b.ee + b.pe;
    std::printf("energy (kinetic + elastic + gravity): change %.4g J/m over the run; "
                "max elastic %.4g J/m\n",
                E1 - E0, [&] {
                    Real e = 0;
                    for (const Sample& x : r.samples)
                        e = std::max(e, x.ee);
                    return e;
                }());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const Options o = parse(argc, argv);
        if (o.caseName == "plate") return runPlate(o);
        if (o.caseName == "csm3") return runCsm3(o);
        if (o.caseName == "freebeam") return runFreeBeam(o);
        throw InputError("unknown case '" + o.caseName + "' (plate, csm3 or freebeam)");
    } catch (const InputError& e) {
        std::cerr << "input error: " << e.what() << '\n';
        return 2;
    } catch (const NumericalError& e) {
        std::cerr << "numerical error: " << e.what() << '\n';
        return 1;
    }
}
