#include "denseBed/analysis/quantities/Spectrum.h"

#include <cmath>
#include <complex>
#include <string>

#include <unsupported/Eigen/FFT>

#include "denseBed/analysis/AnalysisError.h"

namespace denseBed::analysis::quantities {

Detrend parseDetrend(const std::string& word) {
    if (word == "none") return Detrend::None;
    if (word == "mean") return Detrend::Mean;
    if (word == "linear") return Detrend::Linear;
    throw AnalysisError("--detrend '" + word + "': expected none, mean or linear");
}

const char* detrendName(Detrend d) {
    switch (d) {
        case Detrend::None: return "none";
        case Detrend::Mean: return "mean";
        case Detrend::Linear: return "linear";
    }
    return "mean";
}

std::vector<double> removeLinearTrend(const std::vector<double>& signal) {
    // Least squares on the centred index u_i = i - (n-1)/2 (sum u = 0): slope = sum u x / sum u^2,
    // intercept = mean; the residuals x_i - mean - slope u_i.
    const std::size_t n = signal.size();
    std::vector<double> x(n);
    if (n == 0) return x;
    const double c = 0.5 * static_cast<double>(n - 1);
    double mean = 0.0, sux = 0.0, suu = 0.0;
    for (double v : signal) mean += v;
    mean /= static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double u = static_cast<double>(i) - c;
        sux += u * (signal[i] - mean);
        suu += u * u;
    }
    const double slope = suu > 0.0 ? sux / suu : 0.0;
    for (std::size_t i = 0; i < n; ++i) x[i] = signal[i] - mean - slope * (static_cast<double>(i) - c);
    return x;
}

Spectrum amplitudeSpectrum(const std::vector<double>& signal, double dt, Detrend detrend) {
    const std::size_t n = signal.size();
    if (n < 4) throw AnalysisError("spectrum: " + std::to_string(n) + " samples, expected at least 4");
    if (!(dt > 0.0) || !std::isfinite(dt)) throw AnalysisError("spectrum: sample interval must be > 0");
    double mean = 0.0;
    for (double v : signal) {
        if (!std::isfinite(v)) throw AnalysisError("spectrum: the signal has a non-finite sample");
        mean += v;
    }
    mean /= static_cast<double>(n);
    std::vector<double> x(n);
    if (detrend == Detrend::Linear)
        x = removeLinearTrend(signal);
    else if (detrend == Detrend::None)
        x = signal;
    else
        for (std::size_t i = 0; i < n; ++i) x[i] = signal[i] - mean;
    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> X;
    fft.fwd(X, x);
    Spectrum s;
    const std::size_t half = n / 2;
    s.frequency.resize(half + 1);
    s.amplitude.resize(half + 1);
    for (std::size_t k = 0; k <= half; ++k) {
        s.frequency[k] = static_cast<double>(k) / (static_cast<double>(n) * dt);
        // One-sided: 2|X_k|/n, except DC and (even n) Nyquist.
        const double scale = (k == 0 || (n % 2 == 0 && k == half)) ? 1.0 : 2.0;
        s.amplitude[k] = scale * std::abs(X[k]) / static_cast<double>(n);
    }
    std::size_t kmax = 1;
    for (std::size_t k = 1; k <= half; ++k)
        if (s.amplitude[k] > s.amplitude[kmax]) kmax = k;
    s.dominantFrequency = s.frequency[kmax];
    s.dominantAmplitude = s.amplitude[kmax];
    s.refinedFrequency = s.dominantFrequency;
    if (kmax >= 1 && kmax + 1 <= half) {
        const double a = s.amplitude[kmax - 1], b = s.amplitude[kmax], c = s.amplitude[kmax + 1];
        const double den = a - 2.0 * b + c;
        if (den < 0.0) s.refinedFrequency += 0.5 * (a - c) / den / (static_cast<double>(n) * dt);
    }
    return s;
}

double uniformInterval(const std::vector<double>& t, double tol) {
    if (t.size() < 2) throw AnalysisError("spectrum: at least two time samples needed");
    const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    if (!(dt > 0.0)) throw AnalysisError("spectrum: times must increase");
    for (std::size_t i = 1; i < t.size(); ++i)
        if (std::abs((t[i] - t[i - 1]) - dt) > tol * std::max(1.0, std::abs(t[i])) + 1e-3 * dt)
            throw AnalysisError("spectrum: samples are not uniformly spaced (row " + std::to_string(i + 1) + ": dt = " +
                                std::to_string(t[i] - t[i - 1]) + ", mean dt = " + std::to_string(dt) + ")");
    return dt;
}

}  // namespace denseBed::analysis::quantities
