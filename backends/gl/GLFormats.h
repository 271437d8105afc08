#pragma once
// How the interface's formats map onto GL's (internal format, pixel format, pixel type).
#include "gl/GLApi.h"
#include "render/Descriptions.h"

namespace rtgi::gl {

struct GLFormat {
    GLenum internal = 0, format = 0, type = 0;
};

inline GLFormat glFormat(render::Format f) {
    using render::Format;
    switch (render::resolve(f)) {
    case Format::RGBA8: return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
    case Format::RGBA16F: return {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT};
    case Format::RGBA32F: return {GL_RGBA32F, GL_RGBA, GL_FLOAT};
    case Format::RG16F: return {GL_RG16F, GL_RG, GL_HALF_FLOAT};
    case Format::RG32F: return {GL_RG32F, GL_RG, GL_FLOAT};
    case Format::R8: return {GL_R8, GL_RED, GL_UNSIGNED_BYTE};
    case Format::R16F: return {GL_R16F, GL_RED, GL_HALF_FLOAT};
    case Format::R32F: return {GL_R32F, GL_RED, GL_FLOAT};
    case Format::Depth24: return {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT};
    case Format::Depth32F: return {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT};
    case Format::Depth24Stencil8: return {GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8};
    default: return {};
    }
}

inline GLenum glCompare(render::CompareFunc c) {
    using render::CompareFunc;
    switch (c) {
    case CompareFunc::Less: return GL_LESS;
    case CompareFunc::LessEqual: return GL_LEQUAL;
    case CompareFunc::Greater: return GL_GREATER;
    case CompareFunc::GreaterEqual: return GL_GEQUAL;
    case CompareFunc::Equal: return GL_EQUAL;
    case CompareFunc::NotEqual: return GL_NOTEQUAL;
    case CompareFunc::Always: return GL_ALWAYS;
    case CompareFunc::Never: return GL_NEVER;
    case CompareFunc::Count: break;   // refused by validatePipelineDesc
    }
    return GL_LESS;
}

inline GLenum glBlend(render::BlendFactor b) {
    using render::BlendFactor;
    switch (b) {
    case BlendFactor::One: return GL_ONE;
    case BlendFactor::Zero: return GL_ZERO;
    case BlendFactor::SrcAlpha: return GL_SRC_ALPHA;
    case BlendFactor::OneMinusSrcAlpha: return GL_ONE_MINUS_SRC_ALPHA;
    case BlendFactor::DstColor: return GL_DST_COLOR;
    case BlendFactor::SrcColor: return GL_SRC_COLOR;
    case BlendFactor::Count: break;   // refused by validatePipelineDesc
    }
    return GL_ONE;
}

inline GLenum glTopology(render::Topology t) {
    using render::Topology;
    switch (t) {
    case Topology::Triangles: return GL_TRIANGLES;
    case Topology::TriangleStrip: return GL_TRIANGLE_STRIP;
    case Topology::Lines: return GL_LINES;
    case Topology::Points: return GL_POINTS;
    case Topology::Count: break;   // refused by validatePipelineDesc
    }
    return GL_TRIANGLES;
}

inline GLenum glAddress(render::AddressMode a) {
    using render::AddressMode;
    switch (a) {
    case AddressMode::Repeat: return GL_REPEAT;
    case AddressMode::ClampToEdge: return GL_CLAMP_TO_EDGE;
    case AddressMode::MirroredRepeat: return GL_MIRRORED_REPEAT;
    case AddressMode::ClampToBorder: return GL_CLAMP_TO_BORDER;
    case AddressMode::Count: break;   // refused by validateSamplerDesc
    }
    return GL_REPEAT;
}

// Vertex attribute formats: component count, GL type, normalised, integer (IPointer).
struct GLVertexFormat {
    GLint components = 0;
    GLenum type = 0;
    GLboolean normalized = GL_FALSE;
    bool integer = false;
};

inline GLVertexFormat glVertexFormat(render::VertexFormat f) {
    using render::VertexFormat;
    switch (f) {
    case VertexFormat::Float1: return {1, GL_FLOAT};
    case VertexFormat::Float2: return {2, GL_FLOAT};
    case VertexFormat::Float3: return {3, GL_FLOAT};
    case VertexFormat::Float4: return {4, GL_FLOAT};
    case VertexFormat::UByte4: return {4, GL_UNSIGNED_BYTE, GL_FALSE, true};
    case VertexFormat::UByte4Norm: return {4, GL_UNSIGNED_BYTE, GL_TRUE};
    case VertexFormat::Short2: return {2, GL_SHORT, GL_FALSE, true};
    case VertexFormat::Short2Norm: return {2, GL_SHORT, GL_TRUE};
    case VertexFormat::Short4: return {4, GL_SHORT, GL_FALSE, true};
    case VertexFormat::Short4Norm: return {4, GL_SHORT, GL_TRUE};
    case VertexFormat::UShort2: return {2, GL_UNSIGNED_SHORT, GL_FALSE, true};
    case VertexFormat::UShort2Norm: return {2, GL_UNSIGNED_SHORT, GL_TRUE};
    case VertexFormat::Int1: return {1, GL_INT, GL_FALSE, true};
    case VertexFormat::Int2: return {2, GL_INT, GL_FALSE, true};
    case VertexFormat::Int3: return {3, GL_INT, GL_FALSE, true};
    case VertexFormat::Int4: return {4, GL_INT, GL_FALSE, true};
    case VertexFormat::UInt1: return {1, GL_UNSIGNED_INT, GL_FALSE, true};
    case VertexFormat::UInt2: return {2, GL_UNSIGNED_INT, GL_FALSE, true};
    case VertexFormat::UInt3: return {3, GL_UNSIGNED_INT, GL_FALSE, true};
    case VertexFormat::UInt4: return {4, GL_UNSIGNED_INT, GL_FALSE, true};
    default: return {};
    }
}

} // namespace rtgi::gl
