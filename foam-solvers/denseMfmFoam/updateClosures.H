// Closures at the current species fractions, velocities and Theta
// (mfm-closures.md §7.7, one multiFluidClosures call per cell): the mixture
// velocity, eps_max, drag, solid-solid friction, partial stresses, the
// solids normal stress P = p_s + P_f with its alpha derivatives, the
// thermodynamic (segregation) and thermal forces, and the coefficients of
// the Theta equation.
//
// Species momentum force from the thermodynamic force Pi_i (4.6):
//     Pi_i = sum_k T_ik grad n_k + n_i K_i^T grad theta
//          = grad(n_i theta) + x_i grad(p_s - n theta) + G_i,
//     G_i = Pi^ex_i - x_i sum_j Pi^ex_j,  Pi^ex_i = Pi_i - grad(n_i theta)
// (sum_i G_i = 0; G = 0 exactly for N = 1), x_i = n_i/n.  The ideal part
// grad(n_i theta) and x_i grad(p_s - n theta) act on the faces, and so does
// the frictional stress, as w_i grad P_f (w_i the mass fraction: a mixture
// stress outside Pi drives no relative motion, mfm-closures.md (6.3); the
// number fraction pushed the small particles up a bed at rest, docs/mfm.md)
// (pEqn.H), so that the packing is held by the implicit correction and the
// ideal (osmotic) force meets the face inertia: as a cell force, theta
// grad n_i on a species absent from the cell but present next to it had
// nothing to resist it (measured: 106 m/s in a dilute wall cell).  G_i and
// the thermal force t_i grad ln theta are cell forces (UEqns.H); both are
// proportional to n_i.
{

    #include "mixtureVelocity.H"

    const volScalarField divUmix(fvc::div(phiMix));
    const volVectorField gradTheta(fvc::grad(Theta));
    PtrList<volVectorField> gradN(nSpecies);
    forAll(alphas, k)
    {
        gradN.set(k, new volVectorField(fvc::grad(alphas[k]/models.particleVolume(k))));
    }

    denseMfm::mf::MfmInput in;
    denseMfm::mf::MfmResult res;
    scalar eps[denseMfm::mf::maxSpecies], epsC[denseMfm::mf::maxSpecies];
    label nLimited = 0;
    label celli = 0;
    try
    {
        forAll(alphaS, c)
        {
            celli = c;
            scalar total = 0;
            for (label i = 0; i < nSpecies; ++i)
            {
                eps[i] = alphas[i][c];
                total += max(eps[i], 0.0);
            }
            const scalar epsMax = models.cellMaxPacking(eps);
            maxPackingField[c] = epsMax;
            models.closureFractions(eps, epsMax, epsC, nLimited);

            scalar sumBetaByMass = 0;
            for (label i = 0; i < nSpecies; ++i)
            {
                betas[i][c] = models.beta(i, epsC, mag(Ug[c] - Us[i][c]));
                sumBetaByMass += betas[i][c]/models.particleMass(i);
            }
            betaByMass[c] = sumBetaByMass;

            scalar Pf = 0, dPf = 0;
            models.friction().evaluate(total, epsMax, Pf, dPf);

            scalar closureTotal = 0, closureMass = 0;
            for (label i = 0; i < nSpecies; ++i)
            {
                closureTotal += epsC[i];
                closureMass += epsC[i]*models.density(i);
            }
            Pfric[c] = Pf;
            for (label i = 0; i < nSpecies; ++i)
            {
                // An empty cell gives no species a share (as x_i below).
                massFraction[i][c] =
                    closureMass > 0 ? epsC[i]*models.density(i)/closureMass : (nSpecies == 1 ? 1.0 : 0.0);
            }

            if (closureTotal > models.residualAlphaKtgf())
            {
                models.setInput(in, epsC, epsMax, Theta[c], divUmix[c]);
                denseMfm::mf::multiFluidClosures(in, res);
                const scalar th = in.granularTemperature;

                Ps[c] = res.pressure + Pf;
                muS[c] = res.shearViscosity;
                lambdaS[c] = res.bulkViscosity;
                kappaS[c] = res.conductivity;
                psByTheta[c] = res.pressure/th;
                gamma0ByTheta[c] = res.dissipationRate/th;
                gamma1ByTheta[c] = res.dissipationDivergenceCoefficient/th;

                // Excess part: T_ik - theta delta_ik and n_i (K_i^T - 1).
                vector sumPi = Zero;
                vector Pi[denseMfm::mf::maxSpecies];
                scalar sumIdeal = 0;
                for (label i = 0; i < nSpecies; ++i)
                {
                    const scalar ni = res.numberDensity(i);
                    Pi[i] = ni*(res.thermalFactor(i) - 1)*gradTheta[c];
                    for (label k = 0; k < nSpecies; ++k)
                    {
                        const scalar Tex = res.thermodynamicForceMatrix(i, k) - (i == k ? th : 0.0);
                        Pi[i] += Tex*gradN[k][c];
                    }
                    sumPi += Pi[i];
                    idealPressure[i][c] = ni*th;
                    sumIdeal += ni*th;
                }
                Pex[c] = Ps[c] - sumIdeal;
                for (label i = 0; i < nSpecies; ++i)
                {
                    const scalar x = res.numberDensity(i)/res.totalNumberDensity;
                    numberFraction[i][c] = x;
                    segregationForce[i][c] = Pi[i] - x*sumPi;
                    muI[i][c] = res.partialShearViscosity(i);
                    lambdaI[i][c] = res.partialBulkViscosity(i);
                    thermalForce[i][c] = res.thermalForce(i);
                    speciesTheta[i][c] = res.speciesTemperature(i)/models.particleMass(i);
                    // dp_s/dn_i = sum_j T_ji (Gibbs-Duhem), dn_i/d eps_i = 1/v_i
                    scalar dpdn = 0;
                    for (label j = 0; j < nSpecies; ++j)
                    {
                        dpdn += res.thermodynamicForceMatrix(j, i);
                    }
                    dPdAlpha[i][c] = dpdn/models.particleVolume(i) + dPf;
                    for (label j = i + 1; j < nSpecies; ++j)
                    {
                        friction[i*nSpecies + j][c] = res.friction(i, j);
                    }
                }
                for (label i = 0; i < nSpecies; ++i)
                {
                    frictionShare[i][c] = models.frictionByMass() ? massFraction[i][c] : numberFraction[i][c];
                }
                // Stiffness shares of the normal stress x_i grad(p_s) + w_i grad(P_f):
                // y_i = (x_i p_s' + w_i P_f')/(p_s' + P_f'), p_s' = sum_k (eps_k/eps) dp_s/d eps_k.
                scalar pKin = 0;
                for (label k = 0; k < nSpecies; ++k)
                {
                    pKin += epsC[k]/closureTotal*(dPdAlpha[k][c] - dPf);
                }
                for (label i = 0; i < nSpecies; ++i)
                {
                    const scalar stiff = pKin + dPf;
                    stressShareCell[i][c] =
                        stiff > 0
                      ? (numberFraction[i][c]*pKin + frictionShare[i][c]*dPf)/stiff
                      : numberFraction[i][c];
                }
            }
            else
            {
                // No particle-particle interaction below residualAlphaKtgf
                // (thesis: 0.01% solids): no KTGF stress, friction or forces.
                Ps[c] = Pf;
                Pex[c] = Pf;
                muS[c] = lambdaS[c] = kappaS[c] = 0;
                psByTheta[c] = gamma0ByTheta[c] = gamma1ByTheta[c] = 0;
                scalar nTot = 0;
                for (label i = 0; i < nSpecies; ++i)
                {
                    nTot += epsC[i]/models.particleVolume(i);
                }
                for (label i = 0; i < nSpecies; ++i)
                {
                    // An empty cell gives no species a share of the normal
                    // stress (x_i = 0; for one species x = 1, as in the TFM):
                    // a share there would push the absent species of the
                    // neighbouring face with nothing to resist it.
                    numberFraction[i][c] =
                        nTot > 0 ? epsC[i]/models.particleVolume(i)/nTot : (nSpecies == 1 ? 1.0 : 0.0);
                    segregationForce[i][c] = Zero;
                    idealPressure[i][c] = 0;
                    muI[i][c] = lambdaI[i][c] = thermalForce[i][c] = 0;
                    speciesTheta[i][c] = Theta[c]/models.particleMass(i);
                    dPdAlpha[i][c] = dPf;
                    frictionShare[i][c] = models.frictionByMass() ? massFraction[i][c] : numberFraction[i][c];
                    stressShareCell[i][c] = dPf > 0 ? frictionShare[i][c] : numberFraction[i][c];
                    for (label j = i + 1; j < nSpecies; ++j)
                    {
                        friction[i*nSpecies + j][c] = 0;
                    }
                }
            }
        }
    }
    catch (const ::denseBed::ClosureError& err)
    {
        FatalErrorInFunction
            << "MFM closures rejected the state at cell " << celli
            << " (alpha.solids = " << alphaS[celli] << ", Theta = " << Theta[celli]
            << " J)" << nl << "    " << err.what() << exit(FatalError);
    }
    models.addLimited(nLimited);

    auto fix = [](volScalarField& f) { f.correctBoundaryConditions(); };
    fix(Ps); fix(Pex); fix(muS); fix(lambdaS); fix(kappaS); fix(psByTheta);
    fix(gamma0ByTheta); fix(gamma1ByTheta); fix(betaByMass); fix(maxPackingField); fix(Pfric);
    for (label i = 0; i < nSpecies; ++i)
    {
        fix(betas[i]); fix(muI[i]); fix(lambdaI[i]); fix(numberFraction[i]);
        fix(dPdAlpha[i]); fix(thermalForce[i]); fix(speciesTheta[i]); fix(idealPressure[i]);
        fix(massFraction[i]); fix(stressShareCell[i]); fix(frictionShare[i]);
        segregationForce[i].correctBoundaryConditions();
        for (label j = i + 1; j < nSpecies; ++j)
        {
            fix(friction[i*nSpecies + j]);
        }
    }
}
