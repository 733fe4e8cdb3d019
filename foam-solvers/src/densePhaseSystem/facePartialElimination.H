/*---------------------------------------------------------------------------*\
    denseBed: phase-system core shared by denseTfmFoam and denseMfmFoam
-------------------------------------------------------------------------------
Description
    Partial elimination of the inter-phase momentum exchange on the faces,
    for M phases (the gas plus one solids phase in the TFM, plus N species
    in the MFM).  Face momentum of phase k:

        A_k phi_k - sum_{l != k} C_kl phi_l = X_k - W_k s,   s = snGrad(p)|Sf|

    A_k is the diagonal of the phase's momentum matrix (it holds its own
    drag and friction, sum_l C_kl, implicitly), C_kl = C_lk >= 0 the drag
    (gas-solids) or friction (solids-solids) coefficient, X_k the explicit
    face forces and W_k the pressure-force weight.  The M x M system is
    symmetric and diagonally dominant (A_k = a_k + sum_l C_kl, a_k > 0), so
    it is solved per face exactly:

        phi_k = phiStar_k - D_k s,  phiStar = M^-1 X,  D = M^-1 W,

    and the exchange is fully implicit: the time step is not limited by the
    drag or friction relaxation times (mfm-closures.md §9, "a per-cell
    (N+1)-phase partial elimination").  response = M^-1 Y is the face
    response of the phase fluxes to a unit force distributed over the phases
    as Y_k (the solids normal stress: Y = 1 on the one solids phase of the
    TFM, Y_i = x_i on the MFM species), used by the implicit solids-pressure
    correction (solidsContinuity.H).

    M = 2 uses the closed form (det = A1 A2 - C^2); M > 2 an LDLT solve of
    at most 9 x 9 (Eigen, fixed-max storage, no heap allocation per face).

\*---------------------------------------------------------------------------*/

#ifndef densePhase_facePartialElimination_H
#define densePhase_facePartialElimination_H

#include "fvCFD.H"
#include "processorInterfaces.H"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <vector>

namespace Foam
{
namespace densePhase
{

//- Coupling of the M phases on the faces: C[k*M + l] (nullptr: none)
struct faceCoupling
{
    label M;
    std::vector<const surfaceScalarField*> C;

    explicit faceCoupling(label nPhases)
    :
        M(nPhases),
        C(nPhases*nPhases, nullptr)
    {}

    //- Couple phases k and l with the (symmetric) coefficient field c
    void set(label k, label l, const surfaceScalarField& c)
    {
        C[k*M + l] = &c;
        C[l*M + k] = &c;
    }
};


namespace detail
{

//- Solve one face; a, x, w, c accessed through the index lambda
template<class Get>
inline void solveFace
(
    const label M,
    const faceCoupling& cpl,
    const Get& at,
    scalar* phiStar,
    scalar* D,
    scalar* resp
)
{
    if (M == 2)
    {
        const scalar A1 = at.A(0), A2 = at.A(1);
        const scalar c = cpl.C[1] ? at.C(1) : 0.0;
        const scalar det = A1*A2 - c*c;
        const scalar X1 = at.X(0), X2 = at.X(1);
        const scalar W1 = at.W(0), W2 = at.W(1);
        const scalar Y1 = at.Y(0), Y2 = at.Y(1);
        phiStar[0] = (A2*X1 + c*X2)/det;
        phiStar[1] = (A1*X2 + c*X1)/det;
        D[0] = (A2*W1 + c*W2)/det;
        D[1] = (A1*W2 + c*W1)/det;
        resp[0] = (A2*Y1 + c*Y2)/det;
        resp[1] = (A1*Y2 + c*Y1)/det;
        return;
    }

    typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 9, 9> Mat;
    typedef Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 9, 1> Vec;
    Mat m(M, M);
    Vec rhsX(M), rhsW(M), rhsY(M);
    for (label k = 0; k < M; ++k)
    {
        for (label l = 0; l < M; ++l)
        {
            m(k, l) = k == l ? at.A(k) : (cpl.C[k*M + l] ? -at.C(k*M + l) : 0.0);
        }
        rhsX(k) = at.X(k);
        rhsW(k) = at.W(k);
        rhsY(k) = at.Y(k);
    }
    const Eigen::LDLT<Mat> ldlt(m);
    const Vec ps = ldlt.solve(rhsX);
    const Vec d = ldlt.solve(rhsW);
    const Vec r = ldlt.solve(rhsY);
    for (label k = 0; k < M; ++k)
    {
        phiStar[k] = ps(k);
        D[k] = d(k);
        resp[k] = r(k);
    }
}

} // End namespace detail


//- phiStar, D and response (sized M, allocated here) from A, X, W, Y
inline void facePartialElimination
(
    const UPtrList<const surfaceScalarField>& A,
    const faceCoupling& cpl,
    const UPtrList<const surfaceScalarField>& X,
    const UPtrList<const surfaceScalarField>& W,
    const UPtrList<const surfaceScalarField>& Y,
    PtrList<surfaceScalarField>& phiStar,
    PtrList<surfaceScalarField>& D,
    PtrList<surfaceScalarField>& response
)
{
    const label M = cpl.M;
    if (M < 2 || M > 9 || A.size() != M || X.size() != M || W.size() != M || Y.size() != M)
    {
        FatalErrorInFunction
            << "phase system of " << M << " phases (A " << A.size() << ", X "
            << X.size() << ", W " << W.size() << "): 2 to 9 phases supported"
            << exit(FatalError);
    }
    phiStar.setSize(M);
    D.setSize(M);
    response.setSize(M);
    for (label k = 0; k < M; ++k)
    {
        phiStar.set(k, new surfaceScalarField("phiStar" + Foam::name(k), X[k]/A[k]));
        D.set(k, new surfaceScalarField("D" + Foam::name(k), W[k]/A[k]));
        response.set(k, new surfaceScalarField("response" + Foam::name(k), Y[k]/A[k]));
    }

    scalar ps[9], d[9], s[9];

    // Internal faces
    {
        struct getter
        {
            const UPtrList<const surfaceScalarField>& A_;
            const faceCoupling& c_;
            const UPtrList<const surfaceScalarField>& X_;
            const UPtrList<const surfaceScalarField>& W_;
            const UPtrList<const surfaceScalarField>& Y_;
            label f;
            scalar A(label k) const { return A_[k][f]; }
            scalar C(label kl) const { return (*c_.C[kl])[f]; }
            scalar X(label k) const { return X_[k][f]; }
            scalar W(label k) const { return W_[k][f]; }
            scalar Y(label k) const { return Y_[k][f]; }
        } at{A, cpl, X, W, Y, 0};
        const label nFaces = A[0].size();
        for (label f = 0; f < nFaces; ++f)
        {
            at.f = f;
            detail::solveFace(M, cpl, at, ps, d, s);
            for (label k = 0; k < M; ++k)
            {
                phiStar[k][f] = ps[k];
                D[k][f] = d[k];
                response[k][f] = s[k];
            }
        }
    }

    // Boundary faces
    forAll(A[0].boundaryField(), patchi)
    {
        struct getter
        {
            const UPtrList<const surfaceScalarField>& A_;
            const faceCoupling& c_;
            const UPtrList<const surfaceScalarField>& X_;
            const UPtrList<const surfaceScalarField>& W_;
            const UPtrList<const surfaceScalarField>& Y_;
            label p, f;
            scalar A(label k) const { return A_[k].boundaryField()[p][f]; }
            scalar C(label kl) const { return c_.C[kl]->boundaryField()[p][f]; }
            scalar X(label k) const { return X_[k].boundaryField()[p][f]; }
            scalar W(label k) const { return W_[k].boundaryField()[p][f]; }
            scalar Y(label k) const { return Y_[k].boundaryField()[p][f]; }
        } at{A, cpl, X, W, Y, patchi, 0};
        const label nFaces = A[0].boundaryField()[patchi].size();
        for (label f = 0; f < nFaces; ++f)
        {
            at.f = f;
            detail::solveFace(M, cpl, at, ps, d, s);
            for (label k = 0; k < M; ++k)
            {
                phiStar[k].boundaryFieldRef()[patchi][f] = ps[k];
                D[k].boundaryFieldRef()[patchi][f] = d[k];
                response[k].boundaryFieldRef()[patchi][f] = s[k];
            }
        }
    }
}


//- Face weights of the phase body forces (gravity, -alpha grad p): the
//  phase fraction of the cell ABOVE the face (upwind with respect to -g),
//  so that each cell's weight rests on its lower face; faces parallel to g
//  and boundary faces keep the linear weights alphaf (processor faces are
//  internal faces: upwind too).  With linear weights
//  a partly filled surface cell next to an empty one has no discrete
//  equilibrium and the bed never comes to rest (docs/tfm.md).
inline tmp<surfaceScalarField> gravityForceWeights
(
    const volScalarField& alpha,
    const surfaceScalarField& alphaf,
    const surfaceScalarField& ghf,
    const scalar gMag
)
{
    const fvMesh& mesh = alpha.mesh();
    tmp<surfaceScalarField> tw
    (
        new surfaceScalarField
        (
            "alphaW." + alpha.name(),
            upwind<scalar>(mesh, ghf).interpolate(alpha)
        )
    );
    surfaceScalarField& wf = tw.ref();
    scalarField& w = wf.primitiveFieldRef();
    forAll(w, facei)
    {
        if (mag(ghf[facei]) < 1e-8*gMag*mesh.magSf()[facei])
        {
            w[facei] = alphaf[facei];
        }
    }
    forAll(wf.boundaryField(), patchi)
    {
        fvsPatchScalarField& wp = wf.boundaryFieldRef()[patchi];
        const fvsPatchScalarField& ap = alphaf.boundaryField()[patchi];
        if (!isProcessorInterface(mesh.boundary()[patchi]))
        {
            wp = ap;
            continue;
        }
        // As the internal faces: the upwind (cell above) value, linear
        // where the face is parallel to g.
        const scalarField& ghp = ghf.boundaryField()[patchi];
        const scalarField& magSfp = mesh.magSf().boundaryField()[patchi];
        forAll(wp, facei)
        {
            if (mag(ghp[facei]) < 1e-8*gMag*magSfp[facei])
            {
                wp[facei] = ap[facei];
            }
        }
    }
    return tw;
}

} // End namespace densePhase
} // End namespace Foam

#endif

// ************************************************************************* //
