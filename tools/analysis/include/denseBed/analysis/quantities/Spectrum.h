#pragma once
// Amplitude spectrum of a uniformly sampled signal (models.md §6.6: the n-point FFT of the
// pressure-drop or bed-averaged granular-temperature series) and its dominant frequency.
// The FFT is Eigen's (unsupported/Eigen/FFT, kissfft backend: any n, not only powers of two).
#include <cstddef>
#include <string>
#include <vector>

namespace denseBed::analysis::quantities {

struct Spectrum {
    std::vector<double> frequency;   // k / (n dt), k = 0 .. n/2 [Hz]
    std::vector<double> amplitude;   // one-sided amplitude of the detrended signal (a sine of
                                     // amplitude A on a bin gives A)
    double dominantFrequency = 0.0;  // the bin of largest amplitude, k >= 1 [Hz]
    double refinedFrequency = 0.0;   // parabolic interpolation of the peak over its neighbours [Hz]
    double dominantAmplitude = 0.0;
};

// What is removed from the signal before the FFT: nothing, its mean (the default), or its
// least-squares straight line a + b t (a trend, e.g. a segregating s(t), would otherwise put its
// energy into the lowest bins and make the dominant frequency that of the trend).
enum class Detrend { None, Mean, Linear };

// "none", "mean" or "linear"; throws AnalysisError naming the valid words otherwise.
Detrend parseDetrend(const std::string& word);
const char* detrendName(Detrend d);

// n >= 4 samples at interval dt > 0; throws AnalysisError otherwise. Detrend::Mean gives exactly the
// spectrum of the mean-removed signal (bitwise what this function computed before the option).
Spectrum amplitudeSpectrum(const std::vector<double>& signal, double dt, Detrend detrend = Detrend::Mean);

// The signal with its least-squares line over the sample index removed (residuals of the fit).
std::vector<double> removeLinearTrend(const std::vector<double>& signal);

// Sampling interval of a time column, checking that it is uniform (relative tolerance) and increasing.
double uniformInterval(const std::vector<double>& times, double tolerance = 1e-6);

}  // namespace denseBed::analysis::quantities
