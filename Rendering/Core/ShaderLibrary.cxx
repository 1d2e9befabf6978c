#include "ShaderLibrary.h"

#include "ProxyShaderSources.h" // generated: the embedded .glsl files

#include <cstdio>

namespace proxyimages
{
namespace render
{
namespace
{
void ReplaceAll(std::string& s, const std::string& from, const std::string& to)
{
  for (size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size()))
  {
    s.replace(pos, from.size(), to);
  }
}

// The outputs a fragment shader writes, declared with explicit locations.
void ExpandOutputs(std::string& s)
{
  const std::string tag = "//PROXY::Output::Dec";
  const size_t at = s.find(tag);
  if (at == std::string::npos)
  {
    return;
  }
  std::string decl;
  for (int k = 0; k < 8; ++k)
  {
    const std::string use = "gl_FragData[" + std::to_string(k) + "]";
    if (s.find(use) == std::string::npos)
    {
      continue;
    }
    const std::string name = "fragOutput" + std::to_string(k);
    decl += "layout(location = " + std::to_string(k) + ") out vec4 " + name + ";\n";
    ReplaceAll(s, use, name);
  }
  s.replace(s.find(tag), tag.size(), decl);
}
} // namespace

const std::string& ShaderText(const std::string& file)
{
  static const std::map<std::string, std::string> texts = [] {
    std::map<std::string, std::string> m;
    for (int i = 0; i < ProxyShaderCount; ++i)
    {
      m[ProxyShaderFiles[i].Name] = ProxyShaderFiles[i].Text;
    }
    return m;
  }();
  static const std::string none;
  const auto it = texts.find(file);
  return it == texts.end() ? none : it->second;
}

std::string ExpandShader(const std::string& text, const ShaderConstants& constants, bool specialised)
{
  std::string s = text;
  ReplaceAll(s, "//PROXY::Common::Dec", ShaderText("ProxyCommon.glsl"));
  std::string system = "#version 330 core\n" + ShaderText("ProxyCameraModels.glsl") + "\n";
  if (specialised)
  {
    system += "#define PROXY_SPECIALISED 1\n";
    for (const auto& c : constants)
    {
      system += "#define " + c.first + " " + std::to_string(c.second) + "\n";
    }
  }
  const std::string tag = "//PROXY::System::Dec";
  const size_t at = s.find(tag);
  if (at != std::string::npos)
  {
    s.replace(at, tag.size(), system);
  }
  ExpandOutputs(s);
  return s;
}

void ShaderLibrary::OverrideText(const std::string& file, const std::string& text)
{
  if (text.empty())
  {
    this->Overrides.erase(file);
  }
  else
  {
    this->Overrides[file] = text;
  }
  this->Programs.clear();
  this->Failures.clear();
}

const std::string& ShaderLibrary::Text(const std::string& file) const
{
  const auto it = this->Overrides.find(file);
  return it == this->Overrides.end() ? ShaderText(file) : it->second;
}

gl::Program* ShaderLibrary::Get(
  const std::string& vertexFile, const std::string& fragmentFile, const ShaderConstants& constants)
{
  std::string key = vertexFile + "|" + fragmentFile;
  for (const auto& c : constants)
  {
    key += "|" + c.first + "=" + std::to_string(c.second);
  }
  auto it = this->Programs.find(key);
  if (it != this->Programs.end())
  {
    return it->second.get();
  }
  // A program that failed is not built again every frame.
  const auto failed = this->Failures.find(key);
  if (failed != this->Failures.end())
  {
    this->LastError = failed->second;
    return nullptr;
  }
  const std::string& vs = this->Text(vertexFile);
  const std::string& fs = this->Text(fragmentFile);
  auto program = std::make_unique<gl::Program>();
  const bool specialised = !constants.empty();
  if (vs.empty() || fs.empty())
  {
    this->LastError = "no shader file " + (vs.empty() ? vertexFile : fragmentFile);
    this->Failures[key] = this->LastError;
    return nullptr;
  }
  if (!program->Build(
        ExpandShader(vs, constants, specialised), ExpandShader(fs, constants, specialised)))
  {
    this->LastError = vertexFile + " + " + fragmentFile + ": " + program->Log();
    this->Failures[key] = this->LastError;
    return nullptr;
  }
  ++this->CompiledCount;
  return (this->Programs[key] = std::move(program)).get();
}
} // namespace render
} // namespace proxyimages
