#include "renderer/osmesa_renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"
#include "renderer/osmesa_shaders.h"
#include "renderer/render_checks.h"
#include "renderer/shading.h"
#include "worlds/world.h"

namespace hallway {

using render_detail::SrgbTables;
using render_detail::TextureAtlas;

namespace {

// Near clipping plane (metres); the camera keeps kMinWallClearance from
// every surface, so nothing visible is clipped.
constexpr float kNear = 0.01f;
constexpr float kClassicFar = 1000.0f;

struct GlVertex {
  float p[3];
  float n[3];   // the triangle's normal (TriangleNormal) at all three corners
  float st[2];  // texel coordinates (TriangleTexelCoords)
  std::uint32_t label;
  // The material's texture in the atlas: offset, width - 1, height - 1,
  // stride. A flat attribute rather than a uniform array indexed by the
  // material: llvmpipe would gather the array per fragment.
  std::int32_t texture[4];
};

using ClipControlFn = void (*)(GLenum, GLenum);

void CheckGl(const char* what) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw std::runtime_error(std::string("osmesa: GL error ") + std::to_string(e) + " in " + what);
}

GLuint Compile(GLenum type, const std::string& src) {
  const GLuint sh = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(sh, 1, &p, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(sh, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("osmesa: shader compile failed: ") + log);
  }
  return sh;
}

GLuint Link(const std::string& vs, const std::string& fs) {
  const GLuint prog = glCreateProgram();
  const GLuint v = Compile(GL_VERTEX_SHADER, vs);
  const GLuint f = Compile(GL_FRAGMENT_SHADER, fs);
  glAttachShader(prog, v);
  glAttachShader(prog, f);
  glLinkProgram(prog);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(prog, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("osmesa: program link failed: ") + log);
  }
  return prog;
}

// A framebuffer object with its renderbuffers.
struct Target {
  int width = 0;
  int height = 0;
  GLuint fbo = 0;
  std::vector<GLuint> rbos;
  void Release() {
    if (fbo) glDeleteFramebuffers(1, &fbo);
    if (!rbos.empty()) glDeleteRenderbuffers(static_cast<GLsizei>(rbos.size()), rbos.data());
    fbo = 0;
    rbos.clear();
    width = height = 0;
  }
  // formats: colour attachments in order; plus a DEPTH_COMPONENT32F buffer.
  void Make(int w, int h, const std::vector<GLenum>& formats) {
    Release();
    width = w;
    height = h;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    rbos.resize(formats.size() + 1);
    glGenRenderbuffers(static_cast<GLsizei>(rbos.size()), rbos.data());
    std::vector<GLenum> draw;
    for (std::size_t i = 0; i < formats.size(); ++i) {
      glBindRenderbuffer(GL_RENDERBUFFER, rbos[i]);
      glRenderbufferStorage(GL_RENDERBUFFER, formats[i], w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), GL_RENDERBUFFER, rbos[i]);
      draw.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
    }
    glBindRenderbuffer(GL_RENDERBUFFER, rbos.back());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rbos.back());
    glDrawBuffers(static_cast<GLsizei>(draw.size()), draw.data());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) throw std::runtime_error("osmesa: framebuffer incomplete (" + std::to_string(status) + ")");
    CheckGl("framebuffer setup");
  }
};

// A program and the uniform locations the renderer sets per frame.
struct Program {
  GLuint id = 0;
  GLint camera_from_world = -1, proj = -1, depth = -1, camera_world = -1;
};

}  // namespace

struct OsmesaRenderer::Impl {
  RenderOptions options;
  render_detail::CameraSpace camera_space;  // for the per-view camera checks
  SrgbTables srgb;

  // GL state, touched only on the worker thread.
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> dummy_buffer;
  bool reversed_z = false;
  std::string gl_version;
  GLuint vao = 0, vbo = 0, ibo = 0, atlas_buffer = 0, atlas_texture = 0, bucket_buffer = 0, bucket_texture = 0;
  GLsizei vertex_count = 0;
  std::vector<Eigen::Vector3f> centroids;  // per triangle, for the front-to-back order
  std::vector<std::pair<float, GLuint>> order;
  std::vector<GLuint> indices;
  Program main_program, linear_program;
  Target main_target, linear_target;

  // The worker thread and its job queue.
  std::thread worker;
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<std::function<void()>> jobs;
  bool stop = false;

  void WorkerLoop() {
    for (;;) {
      std::function<void()> job;
      {
        std::unique_lock<std::mutex> lock(mutex);
        cv.wait(lock, [&] { return stop || !jobs.empty(); });
        if (jobs.empty()) break;  // stop requested and nothing left
        job = std::move(jobs.front());
        jobs.pop_front();
      }
      job();
    }
    ReleaseGl();
  }

  // Runs fn on the GL thread and waits; exceptions travel back to the caller.
  template <typename Fn>
  auto OnGlThread(Fn fn) -> decltype(fn()) {
    std::packaged_task<decltype(fn())()> task(std::move(fn));
    auto future = task.get_future();
    {
      std::lock_guard<std::mutex> lock(mutex);
      jobs.emplace_back([&task] { task(); });
    }
    cv.notify_one();
    return future.get();
  }

  void ReleaseGl() {
    if (!ctx) return;
    main_target.Release();
    linear_target.Release();
    if (main_program.id) glDeleteProgram(main_program.id);
    if (linear_program.id) glDeleteProgram(linear_program.id);
    if (atlas_texture) glDeleteTextures(1, &atlas_texture);
    if (atlas_buffer) glDeleteBuffers(1, &atlas_buffer);
    if (bucket_texture) glDeleteTextures(1, &bucket_texture);
    if (bucket_buffer) glDeleteBuffers(1, &bucket_buffer);
    if (vbo) glDeleteBuffers(1, &vbo);
    if (ibo) glDeleteBuffers(1, &ibo);
    if (vao) glDeleteVertexArrays(1, &vao);
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    ctx = nullptr;
  }

  Program MakeProgram(bool linear) {
    Program p;
    p.id = Link(render_detail::VertexShaderSource(), render_detail::FragmentShaderSource(linear));
    glUseProgram(p.id);
    p.camera_from_world = glGetUniformLocation(p.id, "u_camera_from_world");
    p.proj = glGetUniformLocation(p.id, "u_proj");
    p.depth = glGetUniformLocation(p.id, "u_depth");
    p.camera_world = glGetUniformLocation(p.id, "u_camera_world");
    glUniform1i(glGetUniformLocation(p.id, "u_atlas"), 0);
    glUniform1i(glGetUniformLocation(p.id, "u_buckets"), 1);
    CheckGl("program setup");
    return p;
  }

  void InitGl(const World& w) {
    if (options.threads > 0) {
      // Read by llvmpipe when the process's first OSMesa context is created
      // (later contexts reuse its worker count). setenv is safe here because
      // nothing else touches the environment meanwhile: this runs on the GL
      // thread while the thread constructing the renderer waits for it, and
      // hallway's other threads (Embree tile workers, the sequence writer)
      // are started after their renderer is built and never read the
      // environment. A library user with threads of its own that read the
      // environment should set LP_NUM_THREADS before starting them and pass
      // threads = 0.
      const std::string n = std::to_string(options.threads == 1 ? 0 : options.threads);
      setenv("LP_NUM_THREADS", n.c_str(), 1);
    }
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) throw std::runtime_error("osmesa: could not create a 3.3 core profile context");
    dummy_buffer.assign(4 * 4 * 4, 0);
    if (!OSMesaMakeCurrent(ctx, dummy_buffer.data(), GL_UNSIGNED_BYTE, 4, 4)) throw std::runtime_error("osmesa: OSMesaMakeCurrent failed");
    gl_version = std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))) + " / " +
                 reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    auto clip_control = reinterpret_cast<ClipControlFn>(OSMesaGetProcAddress("glClipControl"));
    if (clip_control) {
      clip_control(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
      reversed_z = glGetError() == GL_NO_ERROR;
    }

    const TextureAtlas atlas = TextureAtlas::Build(w.materials, srgb);
    // Unindexed vertices: labels, textures and normals are per triangle.
    const Mesh& m = w.mesh;
    std::vector<GlVertex> verts;
    verts.reserve(m.triangles.size() * 3);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const Eigen::Vector3f n = render_detail::TriangleNormal(m, t);
      const TextureAtlas::Entry& e = atlas.entries[m.materials[t]];
      const std::array<Eigen::Vector2f, 3> st = render_detail::TriangleTexelCoords(atlas, m, t);
      for (int corner = 0; corner < 3; ++corner) {
        const std::uint32_t i = m.triangles[t][corner];
        GlVertex v;
        for (int c = 0; c < 3; ++c) {
          v.p[c] = m.positions[i][c];
          v.n[c] = n[c];
        }
        v.st[0] = st[corner].x();
        v.st[1] = st[corner].y();
        v.label = m.labels[t];
        const std::int32_t texture[4] = {static_cast<std::int32_t>(e.offset), e.width - 1, e.height - 1, e.stride};
        std::copy(texture, texture + 4, v.texture);
        verts.push_back(v);
      }
    }
    vertex_count = static_cast<GLsizei>(verts.size());
    for (const auto& tri : m.triangles) centroids.push_back((m.positions[tri[0]] + m.positions[tri[1]] + m.positions[tri[2]]) / 3.0f);
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts.size() * sizeof(GlVertex)), verts.data(), GL_STATIC_DRAW);
    const auto off = [](std::size_t o) { return reinterpret_cast<const void*>(o); };
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(GlVertex), off(offsetof(GlVertex, p)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(GlVertex), off(offsetof(GlVertex, n)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(GlVertex), off(offsetof(GlVertex, st)));
    glEnableVertexAttribArray(3);
    glVertexAttribIPointer(3, 1, GL_UNSIGNED_INT, sizeof(GlVertex), off(offsetof(GlVertex, label)));
    glEnableVertexAttribArray(4);
    glVertexAttribIPointer(4, 4, GL_INT, sizeof(GlVertex), off(offsetof(GlVertex, texture)));
    glGenBuffers(1, &ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);  // part of the vertex array's state
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertex_count * sizeof(GLuint)), nullptr, GL_STREAM_DRAW);
    CheckGl("vertex setup");

    // The atlas, already decoded to linear (SrgbTables::texel: values of
    // half precision, which an RGBA16F buffer holds exactly, so the shader's
    // texel fetch returns the very floats the Embree backend reads).
    glGenBuffers(1, &atlas_buffer);
    glBindBuffer(GL_TEXTURE_BUFFER, atlas_buffer);
    std::vector<Eigen::half> half_atlas(atlas.linear.begin(), atlas.linear.end());
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(half_atlas.size() * sizeof(Eigen::half)), half_atlas.data(), GL_STATIC_DRAW);
    glGenTextures(1, &atlas_texture);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, atlas_texture);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA16F, atlas_buffer);
    // The sRGB encode's bucket table (SrgbTables::Encode).
    glGenBuffers(1, &bucket_buffer);
    glBindBuffer(GL_TEXTURE_BUFFER, bucket_buffer);
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(srgb.buckets.size() * sizeof(std::uint32_t)), srgb.buckets.data(), GL_STATIC_DRAW);
    glGenTextures(1, &bucket_texture);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_BUFFER, bucket_texture);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, bucket_buffer);
    glActiveTexture(GL_TEXTURE0);
    CheckGl("texture buffer setup");

    main_program = MakeProgram(false);
    linear_program = MakeProgram(true);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_DITHER);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(reversed_z ? GL_GREATER : GL_LESS);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
  }

  void Draw(const Program& p, const PinholeIntrinsics& K, const Isometry3& T_world_camera, int scale) {
    glUseProgram(p.id);
    const Eigen::Matrix4f T_camera_world = T_world_camera.inverse().matrix().cast<float>();
    glUniformMatrix4fv(p.camera_from_world, 1, GL_FALSE, T_camera_world.data());  // column-major, as GL wants
    const double w = K.width, h = K.height;
    glUniform4f(p.proj, static_cast<float>(2.0 * K.fx / w), static_cast<float>(2.0 * K.cx / w - 1.0), static_cast<float>(2.0 * K.fy / h),
                static_cast<float>(2.0 * K.cy / h - 1.0));
    if (reversed_z) {
      glUniform2f(p.depth, 0.0f, kNear);  // depth = near / z: 1 at the near plane, 0 at infinity
    } else {
      glUniform2f(p.depth, (kClassicFar + kNear) / (kClassicFar - kNear), -2.0f * kClassicFar * kNear / (kClassicFar - kNear));
    }
    const Vec3 c = T_world_camera.translation();
    glUniform3f(p.camera_world, static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()));
    glViewport(0, 0, K.width * scale, K.height * scale);
    const float depth_clear = reversed_z ? 0.0f : 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &depth_clear);
    glBindVertexArray(vao);
    DrawFrontToBack(c.cast<float>());
    CheckGl("draw");
  }

  // Draws the triangles nearest first (by centroid distance, ties by index,
  // so the order is a function of the pose). The depth test then rejects
  // most hidden fragments before llvmpipe runs the shader for them (it
  // skips a block whose fragments all fail), so about one shader runs per
  // pixel instead of one per covering triangle. The visible surface does
  // not depend on the order: there are no coplanar triangles.
  void DrawFrontToBack(const Eigen::Vector3f& camera) {
    order.clear();
    for (std::size_t t = 0; t < centroids.size(); ++t) order.emplace_back((centroids[t] - camera).squaredNorm(), static_cast<GLuint>(t));
    std::sort(order.begin(), order.end());
    indices.clear();
    for (const auto& [d2, t] : order) indices.insert(indices.end(), {3 * t, 3 * t + 1, 3 * t + 2});
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
  }

  RenderedImage RenderOnGlThread(const PinholeIntrinsics& K, const Isometry3& T_world_camera) {
    RenderedImage out;
    if (main_target.width != K.width || main_target.height != K.height) main_target.Make(K.width, K.height, {GL_RGBA8UI, GL_R16UI, GL_R32F});
    glBindFramebuffer(GL_FRAMEBUFFER, main_target.fbo);
    const GLuint zero_u[4] = {0, 0, 0, 0};
    const GLfloat zero_f[4] = {kNoDepth, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, zero_u);
    glClearBufferuiv(GL_COLOR, 1, zero_u);
    glClearBufferfv(GL_COLOR, 2, zero_f);
    Draw(main_program, K, T_world_camera, 1);

    cv::Mat rgba(K.height, K.width, CV_8UC4);
    out.labels = cv::Mat(K.height, K.width, CV_16UC1);
    out.depth = cv::Mat(K.height, K.width, CV_32FC1);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, K.width, K.height, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, rgba.data);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, K.width, K.height, GL_RED_INTEGER, GL_UNSIGNED_SHORT, out.labels.data);
    glReadBuffer(GL_COLOR_ATTACHMENT2);
    glReadPixels(0, 0, K.width, K.height, GL_RED, GL_FLOAT, out.depth.data);
    CheckGl("read back");
    cv::cvtColor(rgba, out.rgb, cv::COLOR_RGBA2BGR);

    const int ss = options.supersampling;
    if (ss > 1) {
      // The supersampling pass: linear rgb at ss x the resolution (pixel
      // (ss col + k, ss row + a) is the sample at (col + (k + 0.5) / ss,
      // row + (a + 0.5) / ss)), averaged here exactly as the Embree backend does.
      PinholeIntrinsics Ks = K;
      Ks.width = K.width * ss;
      Ks.height = K.height * ss;
      Ks.fx = K.fx * ss;
      Ks.fy = K.fy * ss;
      Ks.cx = K.cx * ss;
      Ks.cy = K.cy * ss;
      if (linear_target.width != Ks.width || linear_target.height != Ks.height) linear_target.Make(Ks.width, Ks.height, {GL_RGBA32F});
      glBindFramebuffer(GL_FRAMEBUFFER, linear_target.fbo);
      const GLfloat black[4] = {0, 0, 0, 0};
      glClearBufferfv(GL_COLOR, 0, black);
      Draw(linear_program, Ks, T_world_camera, 1);
      cv::Mat lin(Ks.height, Ks.width, CV_32FC4);
      glReadBuffer(GL_COLOR_ATTACHMENT0);
      glReadPixels(0, 0, Ks.width, Ks.height, GL_RGBA, GL_FLOAT, lin.data);
      CheckGl("read back (supersampling)");
      const float inv = 1.0f / static_cast<float>(ss * ss);
      for (int row = 0; row < K.height; ++row) {
        std::uint8_t* px = out.rgb.ptr<std::uint8_t>(row);
        for (int col = 0; col < K.width; ++col, px += 3) {
          Eigen::Vector3f sum = Eigen::Vector3f::Zero();
          for (int a = 0; a < ss; ++a) {
            const float* src = lin.ptr<float>(row * ss + a) + 4 * col * ss;
            for (int k = 0; k < ss; ++k) sum += Eigen::Vector3f(src[4 * k], src[4 * k + 1], src[4 * k + 2]);
          }
          const Eigen::Vector3f l = sum * inv;
          px[0] = srgb.Encode(l.z());
          px[1] = srgb.Encode(l.y());
          px[2] = srgb.Encode(l.x());
        }
      }
    }
    return out;
  }
};

OsmesaRenderer::OsmesaRenderer(const World& world, const RenderOptions& options) : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError("render options", why);
  render_detail::CheckWorldForRendering(world);
  impl_->options = options;
  impl_->camera_space = render_detail::CameraSpace::Of(world);
  impl_->worker = std::thread([impl = impl_.get()] { impl->WorkerLoop(); });
  try {
    impl_->OnGlThread([&] { impl_->InitGl(world); });
  } catch (...) {
    {
      std::lock_guard<std::mutex> lock(impl_->mutex);
      impl_->stop = true;
    }
    impl_->cv.notify_one();
    impl_->worker.join();
    throw;
  }
}

OsmesaRenderer::~OsmesaRenderer() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stop = true;
  }
  impl_->cv.notify_one();
  impl_->worker.join();
}

RenderedImage OsmesaRenderer::Render(const PinholeIntrinsics& K, const Isometry3& T_world_camera) {
  render_detail::CheckCamera(impl_->camera_space, K, T_world_camera);
  const int ss = impl_->options.supersampling;
  if (static_cast<long>(K.width) * ss > 16384 || static_cast<long>(K.height) * ss > 16384)
    ThrowInputError("render options", "width x supersampling and height x supersampling must be at most 16384 for osmesa");
  return impl_->OnGlThread([&] { return impl_->RenderOnGlThread(K, T_world_camera); });
}

std::string OsmesaRenderer::GlVersion() const {
  return impl_->OnGlThread([&] { return impl_->gl_version; });
}

}  // namespace hallway
