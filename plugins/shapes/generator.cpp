#include "generator.h"

#include <exception>
#include <new>
#include <utility>

namespace fourveo::shapes {

namespace {

class Generator final : public sdk::ShapeGenerator {
public:
    Generator(std::string id, std::string label, std::string description,
              std::vector<sdk::ParameterSpec> parameters, Build build)
        : m_id(std::move(id))
        , m_label(std::move(label))
        , m_description(std::move(description))
        , m_parameters(std::move(parameters))
        , m_build(std::move(build)) {}

    std::string id() const override { return m_id; }
    std::string label() const override { return translated(m_label); }
    std::string description() const override { return translated(m_description); }
    std::vector<sdk::ParameterSpec> parameters() const override {
        std::vector<sdk::ParameterSpec> shown = m_parameters;
        for (sdk::ParameterSpec &spec : shown) {
            spec.label = translated(spec.label);
            spec.description = translated(spec.description);
        }
        return shown;
    }

    bool generate(const sdk::ResolvedParameters &parameters, TetMesh4 &out,
                  std::string *error) const override {
        // The core throws std::invalid_argument on bad values; a plugin must not let an
        // exception cross into the host.
        try {
            out = m_build(parameters);
            return true;
        } catch (const std::bad_alloc &) {
            if (error)
                *error = QCoreApplication::translate("fourveo::shapes", "%1: out of memory")
                             .arg(QString::fromStdString(m_id))
                             .toStdString();
        } catch (const std::exception &e) {
            if (error)
                *error = e.what();
        }
        return false;
    }

private:
    std::string m_id, m_label, m_description;
    std::vector<sdk::ParameterSpec> m_parameters;
    Build m_build;
};

} // namespace

std::string translated(const std::string &text) {
    return QCoreApplication::translate(kTextContext, text.c_str()).toStdString();
}

sdk::ParameterSpec length(std::string id, std::string label, std::string description,
                          double defaultValue) {
    sdk::ParameterSpec spec;
    spec.id = std::move(id);
    spec.label = std::move(label);
    spec.description = std::move(description);
    spec.type = sdk::ParameterType::Double;
    spec.defaultValue = defaultValue;
    spec.minimum = kMinimumSize;
    spec.maximum = kMaximumSize;
    return spec;
}

sdk::ParameterSpec count(std::string id, std::string label, std::string description,
                         int defaultValue, int minimum, int maximum) {
    sdk::ParameterSpec spec;
    spec.id = std::move(id);
    spec.label = std::move(label);
    spec.description = std::move(description);
    spec.type = sdk::ParameterType::Int;
    spec.defaultValue = defaultValue;
    spec.minimum = minimum;
    spec.maximum = maximum;
    return spec;
}

void addGenerator(GeneratorList &out, std::string id, std::string label, std::string description,
                  std::vector<sdk::ParameterSpec> parameters, Build build) {
    out.push_back(std::make_unique<Generator>(std::move(id), std::move(label),
                                              std::move(description), std::move(parameters),
                                              std::move(build)));
}

} // namespace fourveo::shapes
