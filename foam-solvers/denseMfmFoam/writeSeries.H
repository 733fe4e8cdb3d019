// Time series every seriesInterval (controlDict, default: every write time),
// in postProcessing/denseMfmFoam/<startTime>/bedSeries.dat: per-species
// average height <h>_i = sum_k eps_i,k V_k h_k / sum_k eps_i,k V_k (thesis
// Eq. 2.39 with cell volumes), the overall average, the species volumes
// (conservation) and, for two species, the segregation index s (Eq. 2.40,
// x_small by volume).  The formulas are the closures library's segregation
// algebra.  A quantity that is undefined (the mean height of an absent
// species, s while a species is absent) is written as nan, never as 0.
if (seriesDue())
{
    namespace seg = ::denseBed::closures::segregation;
    const scalarField& V = mesh.V().field();
    scalarField w(mesh.nCells());
    scalarList hAvg(nSpecies), vol(nSpecies);
    for (label i = 0; i < nSpecies; ++i)
    {
        w = max(alphas[i].primitiveField(), 0.0)*V;
        vol[i] = gSum(alphas[i].primitiveField()*V);
        // Serial: the closures' weighted mean; parallel: the same sums reduced.
        const scalar sw = gSum(w);
        hAvg[i] = sw > 0 ? gSum(w*cellHeight)/sw : std::nan("");
        if (!Pstream::parRun() && sw > 0)
        {
            hAvg[i] = seg::weightedAverageHeight(cellHeight.cdata(), w.cdata(), w.size());
        }
    }
    w = max(alphaS.primitiveField(), 0.0)*V;
    const scalar swAll = gSum(w);
    const scalar hAll = swAll > 0 ? gSum(w*cellHeight)/swAll : std::nan("");
    scalar s = std::nan("");
    if (nSpecies == 2)
    {
        const label S = models.diameter(0) <= models.diameter(1) ? 0 : 1;
        const label L = 1 - S;
        // Defined only while both species are present (an empty bed would give 0/0).
        if (vol[S] > 0 && vol[L] > 0 && std::isfinite(hAvg[S]) && std::isfinite(hAvg[L]) && hAvg[L] > 0)
        {
            const scalar xSmall = vol[S]/(vol[S] + vol[L]);
            s = seg::binarySegregationIndex(hAvg[S], hAvg[L], xSmall);
        }
    }
    if (Pstream::master())
    {
        OFstream& os = seriesFile();
        os << runTime.timeName();
        for (label i = 0; i < nSpecies; ++i)
        {
            os << tab << hAvg[i];
        }
        os << tab << hAll;
        if (nSpecies == 2)
        {
            os << tab << s;
        }
        for (label i = 0; i < nSpecies; ++i)
        {
            os << tab << setprecision(16) << vol[i] << setprecision(8);
        }
        os << endl;
    }
}
