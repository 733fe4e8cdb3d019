#pragma once
// Rank-to-rank particle exchange between a DEM decomposition and a gas-mesh decomposition that need not
// match (docs/parallel.md, denseDemFoam). No rank ever holds all particles:
//
//   * each rank publishes the box of its own gas cells (one MPI_Allgather of 6 doubles per rank);
//   * route(): each DEM rank sends each of its particles to every rank whose box, inflated by the
//     particle's kernel reach, touches the particle centre (MPI_Alltoall of the counts);
//   * forward(): per-particle rows (centre, radius, K, v, ...) to those ranks (MPI_Alltoallv);
//   * reverseSum(): per-received-particle rows back to the particle's DEM rank (MPI_Alltoallv), which
//     adds the contributions of all ranks (each rank's partial kernel-weighted sum over its own cells).
//
// Traffic per coupling step: O(local particles x copies), copies = 1 away from processor boundaries.
// Rows are doubles (particle ids up to 2^53 are exact). Collective: every rank calls every member in the
// same order.
#include <mpi.h>

#include <cstddef>
#include <vector>

namespace denseBed::cfdDem {

struct Box {
    double lo[3] = {0.0, 0.0, 0.0};
    double hi[3] = {-1.0, -1.0, -1.0};  // empty (a rank without cells)
};

class ParticleExchange {
public:
    // Works on a duplicate of comm (its collectives cannot meet the caller's messages).
    explicit ParticleExchange(MPI_Comm comm);
    ~ParticleExchange();
    ParticleExchange(const ParticleExchange&) = delete;
    ParticleExchange& operator=(const ParticleExchange&) = delete;

    // Collective: publishes this rank's box of gas cells.
    void setBox(const Box& mine);
    const std::vector<Box>& boxes() const { return boxes_; }

    // Collective: decides where each of the n local particles goes: to rank q if the distance from
    // position[a] to q's box is at most reach[a] (+ 1e-9 of the box diagonal, so that a point on a box
    // face counts as touching on every side).
    void route(std::size_t n, const double* position, const double* reach);

    // Collective: sends `width` doubles per local particle (row a at perParticle + a*width) along the
    // route; `received` gets receivedCount() rows, grouped by source rank in rank order, each group in the
    // source's local order.
    void forward(const double* perParticle, int width, std::vector<double>& received);

    // Collective: sends `width` doubles per received row back to its source and sets perParticle (n x
    // width) of the source to the sum over the ranks it went to (in rank order: deterministic).
    void reverseSum(const double* perReceived, int width, double* perParticle);

    std::size_t localCount() const { return count_; }
    std::size_t sentCount() const { return sendIndex_.size(); }  // copies sent, >= localCount()
    std::size_t receivedCount() const { return received_; }
    // Source rank of each received row (for messages).
    int sourceOf(std::size_t row) const;
    MPI_Comm comm() const { return comm_; }
    int rank() const { return rank_; }
    int size() const { return size_; }

private:
    MPI_Comm comm_;
    int rank_ = 0, size_ = 1;
    std::vector<Box> boxes_;
    std::size_t count_ = 0, received_ = 0;
    std::vector<int> sendIndex_;                 // local particle of each sent copy, grouped by rank
    std::vector<int> sendCounts_, sendOffsets_;  // in particles
    std::vector<int> recvCounts_, recvOffsets_;
    std::vector<int> counts_, displs_, rcounts_, rdispls_;  // in doubles, per call
    std::vector<double> sendBuffer_, recvBuffer_;
};

}  // namespace denseBed::cfdDem
