// fourveo-cli info MESH [--json]: counts, closed / oriented / outward, 4-volume, bounds.
#include "command.h"
#include "exit_codes.h"
#include "mesh_files.h"
#include "scene_files.h"

#include <fourveo/mesh/validate.h>
#include <fourveo/sdk/plugin_registry.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <iostream>

namespace fourveo::cli {

namespace {

QJsonArray toJson(const Vec4 &v) { return {v.x(), v.y(), v.z(), v.w()}; }

std::string text(const Vec4 &v)
{
    return "(" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " + formatNumber(v.z()) +
           ", " + formatNumber(v.w()) + ")";
}

const char *yesNo(bool b) { return b ? "yes" : "no"; }

int report4d(const std::string &path, const TetMesh4 &mesh, bool json)
{
    const MeshReport r = validateMesh(mesh);
    if (json) {
        QJsonObject o;
        o["file"] = QString::fromStdString(path);
        o["kind"] = "tetrahedral-4d";
        o["vertices"] = static_cast<qint64>(r.vertexCount);
        o["tetrahedra"] = static_cast<qint64>(r.tetCount);
        o["cells"] = static_cast<qint64>(mesh.cellCount());
        o["polylines"] = static_cast<qint64>(mesh.polylineCount());
        o["hasNormals"] = !mesh.normals.empty();
        o["hasTexcoords"] = !mesh.texcoords.empty();
        o["hasColors"] = !mesh.colors.empty();
        o["closed"] = r.closed;
        o["boundaryFaces"] = static_cast<qint64>(r.boundaryFaces);
        o["nonManifoldFaces"] = static_cast<qint64>(r.nonManifoldFaces);
        o["oriented"] = r.oriented;
        o["misorientedFaces"] = static_cast<qint64>(r.misorientedFaces);
        o["outward"] = r.outward;
        o["degenerateTetrahedra"] = static_cast<qint64>(r.degenerateTets);
        o["invalidIndices"] = static_cast<qint64>(r.invalidIndices);
        o["volume4"] = r.volume;
        o["valid"] = r.valid();
        o["boundsMin"] = toJson(r.boundsMin);
        o["boundsMax"] = toJson(r.boundsMax);
        std::cout << QJsonDocument(o).toJson(QJsonDocument::Indented).toStdString();
        return ExitOk;
    }
    std::cout << "file:          " << path << "\n"
              << "kind:          4D tetrahedral mesh\n"
              << "vertices:      " << r.vertexCount << "\n"
              << "tetrahedra:    " << r.tetCount << "\n"
              << "cells:         " << mesh.cellCount() << "\n"
              << "polylines:     " << mesh.polylineCount() << "\n"
              << "attributes:    " << (mesh.normals.empty() ? "" : "normals ")
              << (mesh.texcoords.empty() ? "" : "texcoords ")
              << (mesh.colors.empty() ? "" : "colours ")
              << (mesh.normals.empty() && mesh.texcoords.empty() && mesh.colors.empty() ? "none" : "")
              << "\n"
              << "closed:        " << yesNo(r.closed);
    if (!r.closed)
        std::cout << " (" << r.boundaryFaces << " open faces, " << r.nonManifoldFaces
                  << " non-manifold faces)";
    std::cout << "\noriented:      " << yesNo(r.oriented);
    if (!r.oriented)
        std::cout << " (" << r.misorientedFaces << " faces with both tetrahedra on one side)";
    std::cout << "\noutward:       " << yesNo(r.outward) << "\n"
              << "degenerate:    " << r.degenerateTets << "\n";
    if (r.invalidIndices)
        std::cout << "bad indices:   " << r.invalidIndices << "\n";
    std::cout << "4-volume:      " << formatNumber(r.volume) << "\n"
              << "bounds:        " << text(r.boundsMin) << " .. " << text(r.boundsMax) << "\n"
              << "valid:         " << yesNo(r.valid()) << "\n";
    return ExitOk;
}

int report3d(const std::string &path, const TriMesh3 &mesh, bool json)
{
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    if (!mesh.positions.empty()) {
        lo = hi = mesh.positions.front();
        for (const auto &p : mesh.positions) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    }
    if (json) {
        QJsonObject o;
        o["file"] = QString::fromStdString(path);
        o["kind"] = "triangle-3d";
        o["vertices"] = static_cast<qint64>(mesh.positions.size());
        o["triangles"] = static_cast<qint64>(mesh.triangles.size());
        o["segments"] = static_cast<qint64>(mesh.segments.size());
        o["boundsMin"] = QJsonArray{lo.x(), lo.y(), lo.z()};
        o["boundsMax"] = QJsonArray{hi.x(), hi.y(), hi.z()};
        std::cout << QJsonDocument(o).toJson(QJsonDocument::Indented).toStdString();
        return ExitOk;
    }
    std::cout << "file:          " << path << "\n"
              << "kind:          3D triangle mesh\n"
              << "vertices:      " << mesh.positions.size() << "\n"
              << "triangles:     " << mesh.triangles.size() << "\n"
              << "segments:      " << mesh.segments.size() << "\n"
              << "bounds:        (" << formatNumber(lo.x()) << ", " << formatNumber(lo.y()) << ", "
              << formatNumber(lo.z()) << ") .. (" << formatNumber(hi.x()) << ", "
              << formatNumber(hi.y()) << ", " << formatNumber(hi.z()) << ")\n";
    return ExitOk;
}

int run(Context &context, const Arguments &args)
{
    const std::string &path = args.positionals[0];
    if (isScenePath(path))
        return reportScene(context, path, args.has("json"));
    sdk::MeshData data;
    if (const int code = loadMesh(context.registry(), path, data); code != ExitOk)
        return code;
    const bool json = args.has("json");
    if (const auto *mesh4 = std::get_if<TetMesh4>(&data))
        return report4d(path, *mesh4, json);
    return report3d(path, std::get<TriMesh3>(data), json);
}

} // namespace

Command infoCommand()
{
    return {"info",
            "describe a mesh or a scene: counts, closed / oriented / outward, 4-volume, bounds",
            "info MESH|SCENE.fourveo [--json]",
            "For a 4D mesh: vertex, tetrahedron, cell and polyline counts; whether every face is\n"
            "shared by exactly two tetrahedra (closed), with opposite orientations (oriented),\n"
            "and the 4-volume is positive (outward); degenerate tetrahedra; the bounds.\n"
            "For a scene (.fourveo): the frame range, the camera, the node tree with each node's\n"
            "shape and keyed channels, and the frames the keys span.\n"
            "The exit code is 0 whenever the file could be read, valid or not.",
            {{"json", 0, "", "print one JSON object instead of text"}},
            &run,
            1,
            1};
}

} // namespace fourveo::cli
