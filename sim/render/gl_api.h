// GlApi: the OpenGL core entry points the renderer uses, fetched from a
// GlContext (OSMesaGetProcAddress / eglGetProcAddress) instead of linked by
// name, so the same code runs on either backend. Private to sim/render/.
//
// Ownership: plain table of function pointers, valid while its context lives.
// Invariant: after construction every pointer is non-null, else it threw.
#pragma once

#include <GL/glcorearb.h>

#include <stdexcept>
#include <string>

#include "sim/render/gl_context.h"

namespace vine::render {

#define VINE_GL_FUNCTIONS(X)                                              \
  X(PFNGLGETSTRINGPROC, GetString)                                        \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                    \
  X(PFNGLGETERRORPROC, GetError)                                          \
  X(PFNGLVIEWPORTPROC, Viewport)                                          \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                      \
  X(PFNGLCLEARPROC, Clear)                                                \
  X(PFNGLENABLEPROC, Enable)                                              \
  X(PFNGLDISABLEPROC, Disable)                                            \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                        \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                        \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                        \
  X(PFNGLSCISSORPROC, Scissor)                                            \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                                \
  X(PFNGLFINISHPROC, Finish)                                              \
  X(PFNGLFLUSHPROC, Flush)                                                \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                      \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                    \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                      \
  X(PFNGLDRAWBUFFERPROC, DrawBuffer)                                      \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                      \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                      \
  X(PFNGLBUFFERDATAPROC, BufferData)                                      \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                            \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                      \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                            \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)            \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                    \
  X(PFNGLCREATESHADERPROC, CreateShader)                                  \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                  \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                    \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                          \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                  \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                  \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                      \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                    \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                  \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                        \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                      \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                      \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                        \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                        \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                        \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                        \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                        \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                                      \
  X(PFNGLUNIFORM1IVPROC, Uniform1iv)                                      \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                      \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                          \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                    \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                              \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                    \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                      \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                \
  X(PFNGLTEXPARAMETERFVPROC, TexParameterfv)                              \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                            \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                      \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                            \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                  \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)            \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)              \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                          \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                    \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                          \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                    \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                            \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                                  \
  X(PFNGLDRAWELEMENTSBASEVERTEXPROC, DrawElementsBaseVertex)              \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)

struct GlApi {
#define VINE_GL_MEMBER(type, name) type name = nullptr;
  VINE_GL_FUNCTIONS(VINE_GL_MEMBER)
#undef VINE_GL_MEMBER

  explicit GlApi(GlContext& context) {
#define VINE_GL_LOAD(type, name)                                                              \
  name = reinterpret_cast<type>(context.procAddress("gl" #name));                             \
  if (name == nullptr) {                                                                       \
    throw std::runtime_error("renderer: the " + context.backendName() + " GL has no gl" #name); \
  }
    VINE_GL_FUNCTIONS(VINE_GL_LOAD)
#undef VINE_GL_LOAD
  }
};

}  // namespace vine::render
