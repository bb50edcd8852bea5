#include "cli_test_util.h"

#include <fstream>
#include <sstream>

namespace fourveo::cli::test {

ObjFile readObjFile(const QString &path) {
    ObjFile obj;
    std::ifstream in(path.toStdString());
    std::string line;
    std::size_t groupStart = 0; // global index of the current group's first vertex
    while (std::getline(in, line)) {
        if (line.rfind("# ", 0) == 0 || line == "#") {
            obj.comments.push_back(line.size() > 2 ? line.substr(2) : "");
            continue;
        }
        std::istringstream s(line);
        std::string tag;
        s >> tag;
        if (tag == "mtllib") {
            obj.mtllib.push_back(line.substr(7));
        } else if (tag == "o") {
            obj.groups.push_back({line.substr(2), {}, {}, {}, 0});
            groupStart = obj.vertices;
        } else if (tag == "usemtl" && !obj.groups.empty()) {
            obj.groups.back().material = line.substr(7);
        } else if (tag == "v" && !obj.groups.empty()) {
            std::array<double, 3> p{};
            s >> p[0] >> p[1] >> p[2];
            obj.groups.back().v.push_back(p);
            ++obj.vertices;
        } else if (tag == "f" && !obj.groups.empty()) {
            std::array<long, 3> t{};
            for (long &i : t) {
                std::string corner;
                s >> corner;
                i = std::stol(corner.substr(0, corner.find('/'))) - 1 -
                    static_cast<long>(groupStart);
                if (i < 0 || i >= static_cast<long>(obj.groups.back().v.size()))
                    obj.ok = false;
            }
            obj.groups.back().f.push_back(t);
        } else if (tag == "l" && !obj.groups.empty()) {
            ++obj.groups.back().lines;
        }
    }
    return obj;
}

double signedVolume(const ObjGroup &g) {
    double sum = 0;
    for (const auto &t : g.f) {
        const auto &a = g.v[t[0]], &b = g.v[t[1]], &c = g.v[t[2]];
        sum += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
               a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
    return sum / 6.0;
}

bool watertight(const ObjGroup &g) {
    std::map<std::pair<long, long>, int> directed;
    for (const auto &t : g.f)
        for (int k = 0; k < 3; ++k)
            ++directed[{t[k], t[(k + 1) % 3]}];
    for (const auto &[edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        if (count != 1 || reverse == directed.end() || reverse->second != 1)
            return false;
    }
    return !g.f.empty();
}

} // namespace fourveo::cli::test
