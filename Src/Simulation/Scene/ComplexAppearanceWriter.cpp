/**
 * @file Simulation/Scene/ComplexAppearanceWriter.cpp
 */

#include "ComplexAppearanceWriter.h"
#include <algorithm>
#include <charconv>
#include <cmath>

namespace
{
  void appendNumber(std::string& out, float value)
  {
    char buffer[32];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value == 0.f ? 0.f : value);
    out.append(buffer, error == std::errc() ? end : buffer);
  }

  void appendNumber(std::string& out, int value)
  {
    char buffer[16];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
    out.append(buffer, error == std::errc() ? end : buffer);
  }

  /** XML-escaped text for an attribute value or a comment (no "--" in comments). */
  std::string escaped(const std::string& text)
  {
    std::string result;
    for(const char c : text)
      switch(c)
      {
        case '&':
          result += "&amp;";
          break;
        case '<':
          result += "&lt;";
          break;
        case '>':
          result += "&gt;";
          break;
        case '"':
          result += "&quot;";
          break;
        case '-':
          result += (!result.empty() && result.back() == '-') ? "_" : "-";
          break;
        default:
          result += c;
      }
    return result;
  }

  std::string hexColor(const SceneColor& color)
  {
    static const char digits[] = "0123456789abcdef";
    std::string text = "#";
    for(const float channel : {color.r, color.g, color.b, color.a})
    {
      const int value = static_cast<int>(std::lround(std::clamp(channel, 0.f, 1.f) * 255.f));
      text += digits[value >> 4];
      text += digits[value & 15];
    }
    return text;
  }

  /** One list element with rows of `perRow` numbers. */
  template<typename Row> void appendList(std::string& out, const char* tag, const std::string& attributes, std::size_t rows, Row row)
  {
    out += "    <";
    out += tag;
    out += attributes;
    out += ">\n";
    for(std::size_t i = 0; i < rows; ++i)
    {
      out += "      ";
      row(i);
      out += "\n";
    }
    out += "    </";
    out += tag;
    out += ">\n";
  }
}

std::string ComplexAppearanceWriter::write(const SceneMesh& mesh, const std::string& name, const std::string& unit, const SceneColor& color, const std::string& source)
{
  std::string out = "<Simulation>\n  <!-- Written by mcsda scene mesh from " + escaped(source) + ": " + std::to_string(mesh.vertices.size()) +
    " vertices, " + std::to_string(mesh.triangles.size()) + " triangles. -->\n";
  out += "  <ComplexAppearance name=\"" + escaped(name) + "\">\n";
  out += "    <Surface diffuseColor=\"" + hexColor(color) + "\" specularColor=\"#333333\" shininess=\"20\"/>\n";
  const std::string unitAttribute = unit.empty() || unit == "m" ? std::string() : " unit=\"" + escaped(unit) + "\"";
  auto vectorRow = [&out](const Vector3f& v) {
    appendNumber(out, v.x());
    out += ' ';
    appendNumber(out, v.y());
    out += ' ';
    appendNumber(out, v.z());
  };
  appendList(out, "Vertices", unitAttribute, mesh.vertices.size(), [&](std::size_t i) { vectorRow(mesh.vertices[i]); });
  appendList(out, "Normals", "", mesh.normals.size(), [&](std::size_t i) { vectorRow(mesh.normals[i]); });
  if(!mesh.texCoords.empty())
    appendList(out, "TexCoords", "", mesh.texCoords.size(), [&](std::size_t i) {
      appendNumber(out, mesh.texCoords[i].x());
      out += ' ';
      appendNumber(out, mesh.texCoords[i].y());
    });
  appendList(out, "Triangles", "", mesh.triangles.size(), [&](std::size_t i) {
    const SceneMesh::Triangle& triangle = mesh.triangles[i];
    for(int corner = 0; corner < 3; ++corner)
    {
      if(corner)
        out += "  ";
      appendNumber(out, triangle.vertices[corner]);
      out += ' ';
      appendNumber(out, triangle.normals[corner]);
    }
  });
  out += "  </ComplexAppearance>\n</Simulation>\n";
  return out;
}
