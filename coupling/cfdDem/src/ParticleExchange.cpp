#include "denseBed/cfdDem/ParticleExchange.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "denseBed/cfdDem/CouplingClock.h"

namespace denseBed::cfdDem {

namespace {
void check(int rc, const char* what) {
    if (rc != MPI_SUCCESS) {
        char text[MPI_MAX_ERROR_STRING];
        int len = 0;
        MPI_Error_string(rc, text, &len);
        throw CouplingError(std::string("coupling: ") + what + " failed: " + std::string(text, len));
    }
}

// In doubles; MPI counts are int.
int asCount(std::size_t rows, int width) {
    const std::size_t n = rows * static_cast<std::size_t>(width);
    if (n > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        std::ostringstream msg;
        msg << "coupling: " << rows << " particle rows of " << width << " doubles exceed one MPI message (2^31 "
            << "values): run on more ranks";
        throw CouplingError(msg.str());
    }
    return static_cast<int>(n);
}
}  // namespace

ParticleExchange::ParticleExchange(MPI_Comm comm) {
    check(MPI_Comm_dup(comm, &comm_), "MPI_Comm_dup for the particle exchange");
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
    boxes_.resize(size_);
    sendCounts_.assign(size_, 0);
    sendOffsets_.assign(size_ + 1, 0);
    recvCounts_.assign(size_, 0);
    recvOffsets_.assign(size_ + 1, 0);
    counts_.resize(size_), displs_.resize(size_), rcounts_.resize(size_), rdispls_.resize(size_);
}

ParticleExchange::~ParticleExchange() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) MPI_Comm_free(&comm_);
}

void ParticleExchange::setBox(const Box& mine) {
    double mineFlat[6] = {mine.lo[0], mine.lo[1], mine.lo[2], mine.hi[0], mine.hi[1], mine.hi[2]};
    std::vector<double> all(6 * static_cast<std::size_t>(size_));
    check(MPI_Allgather(mineFlat, 6, MPI_DOUBLE, all.data(), 6, MPI_DOUBLE, comm_), "MPI_Allgather of the rank boxes");
    for (int q = 0; q < size_; ++q)
        for (int d = 0; d < 3; ++d) {
            boxes_[q].lo[d] = all[6 * q + d];
            boxes_[q].hi[d] = all[6 * q + 3 + d];
        }
}

void ParticleExchange::route(std::size_t n, const double* x, const double* reach) {
    count_ = n;
    std::fill(sendCounts_.begin(), sendCounts_.end(), 0);
    sendIndex_.clear();
    // Grouped by destination: one pass per rank keeps each group in local order.
    for (int q = 0; q < size_; ++q) {
        const Box& b = boxes_[q];
        if (!(b.hi[0] >= b.lo[0] && b.hi[1] >= b.lo[1] && b.hi[2] >= b.lo[2])) continue;  // no cells
        double diag2 = 0.0;
        for (int d = 0; d < 3; ++d) diag2 += (b.hi[d] - b.lo[d]) * (b.hi[d] - b.lo[d]);
        const double slack = 1e-9 * std::sqrt(diag2);
        for (std::size_t a = 0; a < n; ++a) {
            double dist2 = 0.0;
            for (int d = 0; d < 3; ++d) {
                const double p = x[3 * a + d];
                const double gap = p < b.lo[d] ? b.lo[d] - p : (p > b.hi[d] ? p - b.hi[d] : 0.0);
                dist2 += gap * gap;
            }
            const double r = reach[a] + slack;
            if (dist2 <= r * r) {
                sendIndex_.push_back(static_cast<int>(a));
                ++sendCounts_[q];
            }
        }
    }
    sendOffsets_[0] = 0;
    for (int q = 0; q < size_; ++q) sendOffsets_[q + 1] = sendOffsets_[q] + sendCounts_[q];
    check(MPI_Alltoall(sendCounts_.data(), 1, MPI_INT, recvCounts_.data(), 1, MPI_INT, comm_),
          "MPI_Alltoall of the particle counts");
    recvOffsets_[0] = 0;
    for (int q = 0; q < size_; ++q) recvOffsets_[q + 1] = recvOffsets_[q] + recvCounts_[q];
    received_ = static_cast<std::size_t>(recvOffsets_[size_]);
}

void ParticleExchange::forward(const double* perParticle, int width, std::vector<double>& received) {
    sendBuffer_.resize(sendIndex_.size() * width);
    for (std::size_t s = 0; s < sendIndex_.size(); ++s)
        std::copy(perParticle + static_cast<std::size_t>(sendIndex_[s]) * width,
                  perParticle + static_cast<std::size_t>(sendIndex_[s] + 1) * width, sendBuffer_.data() + s * width);
    for (int q = 0; q < size_; ++q) {
        counts_[q] = asCount(sendCounts_[q], width);
        displs_[q] = asCount(sendOffsets_[q], width);
        rcounts_[q] = asCount(recvCounts_[q], width);
        rdispls_[q] = asCount(recvOffsets_[q], width);
    }
    received.resize(received_ * width);
    check(MPI_Alltoallv(sendBuffer_.data(), counts_.data(), displs_.data(), MPI_DOUBLE, received.data(),
                        rcounts_.data(), rdispls_.data(), MPI_DOUBLE, comm_),
          "MPI_Alltoallv of the particles to the gas ranks");
}

void ParticleExchange::reverseSum(const double* perReceived, int width, double* perParticle) {
    for (int q = 0; q < size_; ++q) {
        counts_[q] = asCount(recvCounts_[q], width);
        displs_[q] = asCount(recvOffsets_[q], width);
        rcounts_[q] = asCount(sendCounts_[q], width);
        rdispls_[q] = asCount(sendOffsets_[q], width);
    }
    recvBuffer_.resize(sendIndex_.size() * width);
    check(MPI_Alltoallv(const_cast<double*>(perReceived), counts_.data(), displs_.data(), MPI_DOUBLE,
                        recvBuffer_.data(), rcounts_.data(), rdispls_.data(), MPI_DOUBLE, comm_),
          "MPI_Alltoallv of the gas values back to the DEM ranks");
    std::fill(perParticle, perParticle + count_ * width, 0.0);
    for (std::size_t s = 0; s < sendIndex_.size(); ++s) {
        double* out = perParticle + static_cast<std::size_t>(sendIndex_[s]) * width;
        const double* in = recvBuffer_.data() + s * width;
        for (int c = 0; c < width; ++c) out[c] += in[c];
    }
}

int ParticleExchange::sourceOf(std::size_t row) const {
    for (int q = 0; q < size_; ++q)
        if (row < static_cast<std::size_t>(recvOffsets_[q + 1])) return q;
    return -1;
}

}  // namespace denseBed::cfdDem
