#include "render/Formats.h"

namespace rtgi::render {

bool isDepthFormat(Format f) {
    f = resolve(f);
    return f == Format::Depth24 || f == Format::Depth32F || f == Format::Depth24Stencil8;
}

bool isColorFormat(Format f) { return f != Format::Count && !isDepthFormat(f); }

std::uint32_t bytesPerTexel(Format f) {
    switch (resolve(f)) {
    case Format::RGBA8: return 4;
    case Format::RGBA16F: return 8;
    case Format::RGBA32F: return 16;
    case Format::RG16F: return 4;
    case Format::RG32F: return 8;
    case Format::R8: return 1;
    case Format::R16F: return 2;
    case Format::R32F: return 4;
    case Format::Depth24: return 4;
    case Format::Depth32F: return 4;
    case Format::Depth24Stencil8: return 4;
    default: return 0;
    }
}

std::string_view toString(Format f) {
    switch (resolve(f)) {
    case Format::RGBA8: return "RGBA8";
    case Format::RGBA16F: return "RGBA16F";
    case Format::RGBA32F: return "RGBA32F";
    case Format::RG16F: return "RG16F";
    case Format::RG32F: return "RG32F";
    case Format::R8: return "R8";
    case Format::R16F: return "R16F";
    case Format::R32F: return "R32F";
    case Format::Depth24: return "Depth24";
    case Format::Depth32F: return "Depth32F";
    case Format::Depth24Stencil8: return "Depth24Stencil8";
    default: return "invalid";
    }
}

std::uint32_t bytesPerPixel(ReadFormat f) {
    switch (f) {
    case ReadFormat::RGBA8: return 4;
    case ReadFormat::RGBA32F: return 16;
    case ReadFormat::R32F: return 4;
    }
    return 0;
}

std::uint32_t vertexFormatSize(VertexFormat f) {
    switch (f) {
    case VertexFormat::Float1: case VertexFormat::Int1: case VertexFormat::UInt1: return 4;
    case VertexFormat::Float2: case VertexFormat::Int2: case VertexFormat::UInt2: return 8;
    case VertexFormat::Float3: case VertexFormat::Int3: case VertexFormat::UInt3: return 12;
    case VertexFormat::Float4: case VertexFormat::Int4: case VertexFormat::UInt4: return 16;
    case VertexFormat::UByte4: case VertexFormat::UByte4Norm: return 4;
    case VertexFormat::Short2: case VertexFormat::Short2Norm: return 4;
    case VertexFormat::UShort2: case VertexFormat::UShort2Norm: return 4;
    case VertexFormat::Short4: case VertexFormat::Short4Norm: return 8;
    default: return 0;
    }
}

} // namespace rtgi::render
