#include "materials.h"

#include <Qt3DRender/QBlendEquation>
#include <Qt3DRender/QBlendEquationArguments>
#include <Qt3DRender/QCullFace>
#include <Qt3DRender/QDepthTest>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QLineWidth>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QNoDepthMask>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>

#include <QVector4D>

#include <iterator>

namespace fourveo::viewport {

namespace {

// Lit: a key light from the upper left and a head light, both in camera space, so the shading
// does not change as the artist tumbles. Back faces are lit as front faces.
const char *kSolidVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec3 vertexNormal;
in vec4 vertexColor;
uniform mat4 modelView;
uniform mat3 modelViewNormal;
uniform mat4 mvp;
uniform vec4 tint;
out vec3 vNormal;
out vec3 vPosition;
out vec4 vColor;
void main() {
    vNormal = modelViewNormal * vertexNormal;
    vPosition = (modelView * vec4(vertexPosition, 1.0)).xyz;
    vColor = tint.a > 0.0 ? tint : vertexColor;
    gl_Position = mvp * vec4(vertexPosition, 1.0);
}
)";

const char *kSolidFragment = R"(#version 330 core
in vec3 vNormal;
in vec3 vPosition;
in vec4 vColor;
uniform float highlight;
out vec4 fragColor;
void main() {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing)
        n = -n;
    vec3 v = normalize(-vPosition);
    vec3 key = normalize(vec3(-0.45, 0.75, 0.5));
    float facing = max(dot(n, v), 0.0);
    float diffuse = 0.6 * max(dot(n, key), 0.0) + 0.3 * facing;
    // s^40 by squaring: pow() is a log and an exp per fragment, which software GL feels.
    float s = max(dot(n, normalize(key + v)), 0.0);
    float s2 = s * s, s4 = s2 * s2, s8 = s4 * s4, s32 = s8 * s8 * s8 * s8;
    vec3 c = vColor.rgb * (0.25 + diffuse) + vec3(0.2 * s32 * s8);
    if (highlight > 0.0) {
        float rim = (1.0 - facing) * (1.0 - facing);
        c = mix(c, vec3(0.4, 1.0, 0.6), highlight * (0.15 + 0.7 * rim));
    }
    fragColor = vec4(c, 1.0);
}
)";

const char *kUnlitVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec4 vertexColor;
uniform mat4 mvp;
uniform vec4 tint;
uniform float highlight;
uniform float alphaScale;
out vec4 vColor;
void main() {
    vec4 c = tint.a > 0.0 ? tint : vertexColor;
    vColor = vec4(mix(c.rgb, vec3(0.55, 1.0, 0.7), highlight * 0.6), c.a * alphaScale);
    gl_Position = mvp * vec4(vertexPosition, 1.0);
}
)";

const char *kUnlitFragment = R"(#version 330 core
in vec4 vColor;
out vec4 fragColor;
void main() { fragColor = vColor; }
)";

// A marker: a square facing the camera at the front of its sphere, as large as the rim
// (r·1.25 + 0.004: a fixed fraction of the radius plus a little, so the smallest markers still
// show a rim). Inside the radius the sphere's normal
// follows from where the fragment is; between the radius and the rim, the tint.
const char *kMarkerVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec3 vertexNormal;
in vec4 vertexColor;
uniform mat4 modelView;
uniform mat4 projectionMatrix;
out vec2 vCorner;
out float vInner;
out vec4 vColor;
void main() {
    float r = vertexNormal.z;
    float rim = r * 1.25 + 0.004;
    vec4 c = modelView * vec4(vertexPosition, 1.0);
    c.xy += vertexNormal.xy * rim;
    c.z += r;
    vCorner = vertexNormal.xy;
    vInner = r / rim;
    vColor = vertexColor;
    gl_Position = projectionMatrix * c;
}
)";

const char *kMarkerFragment = R"(#version 330 core
in vec2 vCorner;
in float vInner;
in vec4 vColor;
uniform vec4 tint;
out vec4 fragColor;
void main() {
    float d2 = dot(vCorner, vCorner);
    if (d2 > 1.0)
        discard;
    vec2 q = vCorner / vInner;
    float q2 = dot(q, q);
    if (q2 > 1.0) {
        fragColor = vec4(tint.rgb, 1.0);
        return;
    }
    vec3 n = vec3(q, sqrt(1.0 - q2));
    vec3 key = normalize(vec3(-0.45, 0.75, 0.5));
    float diffuse = 0.6 * max(dot(n, key), 0.0) + 0.3 * n.z;
    float s = max(dot(n, normalize(key + vec3(0.0, 0.0, 1.0))), 0.0);
    float s2 = s * s, s4 = s2 * s2, s8 = s4 * s4, s32 = s8 * s8 * s8 * s8;
    fragColor = vec4(vColor.rgb * (0.25 + diffuse) + vec3(0.2 * s32 * s8), 1.0);
}
)";

Qt3DRender::QEffect *makeEffect(EffectKind kind, Qt3DCore::QNode *owner) {
    using namespace Qt3DRender;
    auto *effect = new QEffect(owner);
    auto *technique = new QTechnique;
    technique->graphicsApiFilter()->setApi(QGraphicsApiFilter::OpenGL);
    technique->graphicsApiFilter()->setProfile(QGraphicsApiFilter::CoreProfile);
    technique->graphicsApiFilter()->setMajorVersion(3);
    technique->graphicsApiFilter()->setMinorVersion(3);

    auto *pass = new QRenderPass;
    auto *program = new QShaderProgram;
    const bool lit = kind == EffectKind::Solid, marker = kind == EffectKind::Marker;
    program->setVertexShaderCode(marker ? kMarkerVertex : lit ? kSolidVertex : kUnlitVertex);
    program->setFragmentShaderCode(marker ? kMarkerFragment
                                   : lit  ? kSolidFragment
                                          : kUnlitFragment);
    pass->setShaderProgram(program);

    auto *depth = new QDepthTest;
    depth->setDepthFunction(QDepthTest::LessOrEqual);
    pass->addRenderState(depth);
    auto *cull = new QCullFace;
    cull->setMode(QCullFace::NoCulling);
    pass->addRenderState(cull);
    if (kind == EffectKind::Translucent) {
        auto *blend = new QBlendEquation;
        blend->setBlendFunction(QBlendEquation::Add);
        auto *args = new QBlendEquationArguments;
        args->setSourceRgba(QBlendEquationArguments::SourceAlpha);
        args->setDestinationRgba(QBlendEquationArguments::OneMinusSourceAlpha);
        pass->addRenderState(blend);
        pass->addRenderState(args);
        pass->addRenderState(new QNoDepthMask);
    }
    if (kind == EffectKind::WideLines) {
        auto *width = new QLineWidth;
        width->setValue(2.0f);
        pass->addRenderState(width);
    }
    technique->addRenderPass(pass);
    effect->addTechnique(technique);
    return effect;
}

} // namespace

Effects::Effects(Qt3DCore::QNode *owner) {
    for (int i = 0; i < int(std::size(m_effects)); ++i)
        m_effects[i] = makeEffect(EffectKind(i), owner);
}

void Material::setTint(const QColor &color) const {
    tint->setValue(QVector4D(color.redF(), color.greenF(), color.blueF(), color.alphaF()));
}

void Material::setHighlight(float amount) const {
    highlight->setValue(amount);
}

Material makeMaterial(const Effects &effects, EffectKind kind, Qt3DCore::QNode *parent) {
    Material m;
    m.material = new Qt3DRender::QMaterial(parent);
    m.material->setEffect(effects.effect(kind));
    m.tint = new Qt3DRender::QParameter(QStringLiteral("tint"), QVector4D(0, 0, 0, 0));
    m.highlight = new Qt3DRender::QParameter(QStringLiteral("highlight"), 0.0f);
    // Projection faces and edges share their vertices; the faces' material makes them faint.
    // Fainter than viz::kProjectionFaceAlpha: a tesseract's projection stacks up to six faces
    // over its centre, and the slice inside (mode "both") must still show through.
    m.material->addParameter(new Qt3DRender::QParameter(
        QStringLiteral("alphaScale"), kind == EffectKind::Translucent ? kFaceAlpha : 1.0f));
    m.material->addParameter(m.tint);
    m.material->addParameter(m.highlight);
    return m;
}

} // namespace fourveo::viewport
