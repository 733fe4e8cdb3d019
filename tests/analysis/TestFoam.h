#pragma once
// Writers for small OpenFOAM files (fields and a one-cell-deep blockMesh-like polyMesh), ASCII or
// binary, for the reader and bubble tests.
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "TestFiles.h"

namespace denseBed::analysis::test {

inline std::string foamHeader(const std::string& cls, const std::string& object, bool binary) {
    return "/*--------------------------------*- C++ -*----------------------------------*\\\n"
           "  =========                 |\n"
           "\\*---------------------------------------------------------------------------*/\n"
           "FoamFile\n{\n    version     2.0;\n    format      " +
           std::string(binary ? "binary" : "ascii") + ";\n    arch        \"LSB;label=32;scalar=64\";\n    class       " + cls +
           ";\n    location    \"0.1\";\n    object      " + object + ";\n}\n// * * * * * * * * * * //\n\n";
}

template <class T>
std::string rawBytes(const std::vector<T>& v) {
    std::string s(v.size() * sizeof(T), '\0');
    if (!v.empty()) std::memcpy(&s[0], v.data(), s.size());
    return s;
}

// volScalarField with a nonuniform internalField.
inline std::string scalarFieldText(const std::vector<double>& v, bool binary, const std::string& object = "alpha.air") {
    std::ostringstream o;
    o.precision(17);
    o << foamHeader("volScalarField", object, binary) << "dimensions      [0 0 0 0 0 0 0];\n\n"
      << "internalField   nonuniform List<scalar> \n" << v.size() << "\n(";
    if (binary) {
        o << rawBytes(v);
    } else {
        o << "\n";
        for (double x : v) o << x << "\n";
    }
    o << ")\n;\n\nboundaryField\n{\n    walls\n    {\n        type            zeroGradient;\n    }\n}\n";
    return o.str();
}

// points, faces, owner, neighbour of an nx x ny x 1 box mesh of [0,Lx] x [0,Ly] x [0,dz] (x horizontal,
// y vertical, z the one-cell depth); cells numbered i + nx*j.
inline std::string writeBoxMesh(const std::string& dirName, int nx, int ny, double Lx, double Ly, double dz, bool binary,
                                const std::vector<double>* yEdges = nullptr) {
    auto P = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
    auto C = [&](int i, int j) { return i + nx * j; };
    std::vector<double> pts;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) {
                pts.push_back(Lx * i / nx);
                pts.push_back(yEdges ? (*yEdges)[static_cast<std::size_t>(j)] : Ly * j / ny);
                pts.push_back(dz * k);
            }
    std::vector<std::vector<int>> faces;
    std::vector<int> owner, neighbour;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            if (i + 1 < nx) {
                faces.push_back({P(i + 1, j, 0), P(i + 1, j + 1, 0), P(i + 1, j + 1, 1), P(i + 1, j, 1)});
                owner.push_back(C(i, j));
                neighbour.push_back(C(i + 1, j));
            }
            if (j + 1 < ny) {
                faces.push_back({P(i, j + 1, 0), P(i, j + 1, 1), P(i + 1, j + 1, 1), P(i + 1, j + 1, 0)});
                owner.push_back(C(i, j));
                neighbour.push_back(C(i, j + 1));
            }
        }
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            faces.push_back({P(i, j, 0), P(i, j + 1, 0), P(i + 1, j + 1, 0), P(i + 1, j, 0)});
            owner.push_back(C(i, j));
            faces.push_back({P(i, j, 1), P(i + 1, j, 1), P(i + 1, j + 1, 1), P(i, j + 1, 1)});
            owner.push_back(C(i, j));
            if (i == 0) {
                faces.push_back({P(0, j, 0), P(0, j, 1), P(0, j + 1, 1), P(0, j + 1, 0)});
                owner.push_back(C(i, j));
            }
            if (i == nx - 1) {
                faces.push_back({P(nx, j, 0), P(nx, j + 1, 0), P(nx, j + 1, 1), P(nx, j, 1)});
                owner.push_back(C(i, j));
            }
            if (j == 0) {
                faces.push_back({P(i, 0, 0), P(i + 1, 0, 0), P(i + 1, 0, 1), P(i, 0, 1)});
                owner.push_back(C(i, j));
            }
            if (j == ny - 1) {
                faces.push_back({P(i, ny, 0), P(i, ny, 1), P(i + 1, ny, 1), P(i + 1, ny, 0)});
                owner.push_back(C(i, j));
            }
        }
    const std::string dir = dirName + "/constant/polyMesh";
    {
        std::ostringstream o;
        o.precision(17);
        o << foamHeader("vectorField", "points", binary) << pts.size() / 3 << "\n(";
        if (binary) o << rawBytes(pts);
        else
            for (std::size_t i = 0; i < pts.size(); i += 3) o << "\n(" << pts[i] << " " << pts[i + 1] << " " << pts[i + 2] << ")";
        o << (binary ? ")\n" : "\n)\n");
        writeFile(dir + "/points", o.str());
    }
    {
        std::ostringstream o;
        o << foamHeader(binary ? "faceCompactList" : "faceList", "faces", binary);
        if (binary) {
            std::vector<int> off{0}, flat;
            for (auto& f : faces) {
                flat.insert(flat.end(), f.begin(), f.end());
                off.push_back(static_cast<int>(flat.size()));
            }
            o << off.size() << "\n(" << rawBytes(off) << ")\n\n" << flat.size() << "\n(" << rawBytes(flat) << ")\n";
        } else {
            o << faces.size() << "\n(\n";
            for (auto& f : faces) o << "4(" << f[0] << " " << f[1] << " " << f[2] << " " << f[3] << ")\n";
            o << ")\n";
        }
        writeFile(dir + "/faces", o.str());
    }
    auto labels = [&](const std::string& name, const std::vector<int>& v) {
        std::ostringstream o;
        o << foamHeader("labelList", name, binary) << v.size() << "\n(";
        if (binary) o << rawBytes(v);
        else
            for (int x : v) o << "\n" << x;
        o << (binary ? ")\n" : "\n)\n");
        writeFile(dir + "/" + name, o.str());
    };
    labels("owner", owner);
    labels("neighbour", neighbour);
    return tempPath(dir);
}

}  // namespace denseBed::analysis::test
