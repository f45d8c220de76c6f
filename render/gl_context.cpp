#include "render/gl_context.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

namespace pushbelt {

OffscreenContext& OffscreenContext::instance() {
  static OffscreenContext context;
  OSMesaMakeCurrent(static_cast<OSMesaContext>(context.context_), context.dummy_.data(), GL_UNSIGNED_BYTE, 16, 16);
  return context;
}

// A core profile: the shaders below are GLSL 3.30; llvmpipe offers up to 4.5.
OffscreenContext::OffscreenContext() : dummy_(16 * 16 * 4) {
  const int attributes[] = {OSMESA_FORMAT,         OSMESA_RGBA, OSMESA_DEPTH_BITS,           24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,    OSMESA_CONTEXT_MINOR_VERSION, 3,  0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attributes, nullptr);
  if (ctx == nullptr) throw RenderError("OSMesa could not create an OpenGL 3.3 core context (is libosmesa6 installed?)");
  context_ = ctx;
  if (!OSMesaMakeCurrent(ctx, dummy_.data(), GL_UNSIGNED_BYTE, 16, 16)) throw RenderError("OSMesa could not make its context current");
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples_);
  GLint rb = 0, vp[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &rb);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
  max_size_ = std::min<int>(rb, std::min(vp[0], vp[1]));
  const GLubyte* name = glGetString(GL_RENDERER);
  renderer_ = name ? reinterpret_cast<const char*>(name) : "unknown";
}

RenderTarget::RenderTarget(int width, int height, int samples) : width_(width), height_(height), samples_(samples) {
  auto make = [&](unsigned& fbo, unsigned& colour, unsigned* depth, int n) {
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &colour);
    glBindRenderbuffer(GL_RENDERBUFFER, colour);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    if (depth) {
      glGenRenderbuffers(1, depth);
      glBindRenderbuffer(GL_RENDERBUFFER, *depth);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_DEPTH_COMPONENT24, width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, *depth);
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("off-screen framebuffer of " + std::to_string(width) + "x" + std::to_string(height) + " is not supported");
    }
  };
  make(draw_fbo_, colour_rb_, &depth_rb_, samples_);
  if (samples_ > 0) make(resolve_fbo_, resolve_rb_, nullptr, 0);
}

RenderTarget::~RenderTarget() {
  const GLuint fbos[2] = {draw_fbo_, resolve_fbo_};
  const GLuint rbs[3] = {colour_rb_, depth_rb_, resolve_rb_};
  glDeleteFramebuffers(2, fbos);
  glDeleteRenderbuffers(3, rbs);
}

void RenderTarget::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_); }

std::vector<std::uint8_t> RenderTarget::read_rgba() const {
  GLuint source = draw_fbo_;
  if (samples_ > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    source = resolve_fbo_;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  std::vector<std::uint8_t> pixels(std::size_t(width_) * height_ * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  if (glGetError() != GL_NO_ERROR) throw RenderError("reading the rendered image back failed");
  return pixels;
}

unsigned compile_program(const char* vertex_source, const char* fragment_source) {
  auto stage = [](GLenum kind, const char* source) {
    const GLuint s = glCreateShader(kind);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048];
      glGetShaderInfoLog(s, sizeof log, nullptr, log);
      throw RenderError(std::string("shader did not compile: ") + log);
    }
    return s;
  };
  const GLuint vs = stage(GL_VERTEX_SHADER, vertex_source), fs = stage(GL_FRAGMENT_SHADER, fragment_source);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    throw RenderError(std::string("shader program did not link: ") + log);
  }
  return program;
}

}  // namespace pushbelt
