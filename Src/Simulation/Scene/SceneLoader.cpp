/**
 * @file Simulation/Scene/SceneLoader.cpp
 *
 * The instantiation of the <Scene>: every element is first turned into an Instance (its ref
 * chain, merged attributes with placeholders resolved, effective children, scope of Sets),
 * then interpreted by the function for its class.
 */

#include "SceneLoader.h"
#include "MeshFileImporter.h"
#include "SceneError.h"
#include "SceneModelBuilder.h"
#include "SceneUnits.h"
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>

namespace
{
  using C = SceneElementClass;
  using Q = SceneUnits::Quantity;

  /** The variables of one instantiated element, with the enclosing scopes behind it. */
  struct Scope
  {
    const Scope* parent = nullptr;
    std::vector<std::pair<std::string, std::string>> variables;

    const std::string* find(const std::string& name) const
    {
      for(const Scope* scope = this; scope; scope = scope->parent)
        for(const auto& [variable, value] : scope->variables)
          if(variable == name)
            return &value;
      return nullptr;
    }
  };

  /** An attribute after merging, with placeholders resolved. */
  struct ResolvedAttribute
  {
    const SceneXmlAttribute* source;
    int file;
    std::string value;
  };

  /** An element with its refs applied. */
  struct Instance
  {
    const SceneXmlElement* element = nullptr;
    Scope scope;
    std::vector<const SceneXmlElement*> definitions; /**< The element, then the macros of its ref chain. */
    std::vector<ResolvedAttribute> attributes;
    std::vector<const SceneXmlElement*> children; /**< Without the Sets. */
    const SceneXmlElement* text = nullptr; /**< The definition whose number list counts. */

    const SceneElementType& type() const { return *element->type; }
    std::string tag() const { return "<" + std::string(element->type->name) + ">"; }

    const ResolvedAttribute* attribute(const char* name) const
    {
      for(const ResolvedAttribute& attribute : attributes)
        if(attribute.source->name == name)
          return &attribute;
      return nullptr;
    }

    std::string name() const
    {
      const ResolvedAttribute* attribute = this->attribute("name");
      return attribute ? attribute->value : std::string();
    }
  };

  /** Where children are built: the owning object and the frame relative to it. */
  struct Context
  {
    int object = -1;
    std::string path;
    Pose3f objectPose;
    Pose3f frame; /**< Of the parent element, relative to the object. */
    int joint = -1; /**< For the body of a joint. */
    SceneJoint::Kind jointKind = SceneJoint::hinge;
    int appearance = -1;
    int geometry = -1;
    bool inSensor = false;
  };

  /** A number of a number list, with its line. */
  struct Token
  {
    std::string_view text;
    int line;
  };

  /** The value with its placeholders replaced; nothing if it grows beyond maxValueLength. */
  std::optional<std::string> resolvePlaceholders(const std::string& value, const Scope& scope)
  {
    if(value.find('$') == std::string::npos)
      return value;
    std::string result;
    const std::size_t size = value.size();
    for(std::size_t i = 0; i < size; ++i)
    {
      if(value[i] != '$')
      {
        result += value[i];
        continue;
      }
      std::size_t nameBegin = i + 1, nameEnd = i + 1, end = i + 1;
      if(i + 1 < size && (value[i + 1] == '(' || value[i + 1] == '{'))
      {
        const std::size_t close = value.find(value[i + 1] == '(' ? ')' : '}', i + 2);
        if(close == std::string::npos)
        {
          result += '$';
          continue;
        }
        nameBegin = i + 2;
        nameEnd = close;
        end = close + 1;
      }
      else
      {
        while(nameEnd < size && (std::isalnum(static_cast<unsigned char>(value[nameEnd])) || value[nameEnd] == '_'))
          ++nameEnd;
        end = nameEnd;
      }
      const std::string* replacement = nameEnd > nameBegin ? scope.find(value.substr(nameBegin, nameEnd - nameBegin)) : nullptr;
      if(replacement)
        result += *replacement;
      else
        result.append(value, i, end - i);
      if(result.size() > SceneLoader::maxValueLength)
        return std::nullopt;
      i = end - 1;
    }
    return result;
  }

  /** Splits a number list into tokens; '#' starts a comment up to the end of the line. */
  std::vector<Token> tokenize(const SceneXmlElement& element)
  {
    std::vector<Token> tokens;
    const std::string& text = element.text;
    int line = element.textLine;
    for(std::size_t i = 0; i < text.size();)
    {
      const char c = text[i];
      if(c == '\n')
      {
        ++line;
        ++i;
      }
      else if(c == ' ' || c == '\t' || c == '\r')
        ++i;
      else if(c == '#')
      {
        while(i < text.size() && text[i] != '\n')
          ++i;
      }
      else
      {
        const std::size_t begin = i;
        while(i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r' && text[i] != '\n' && text[i] != '#')
          ++i;
        tokens.push_back({std::string_view(text).substr(begin, i - begin), line});
      }
    }
    return tokens;
  }

  class Instantiator
  {
  public:
    Instantiator(const SceneSource& source) : source(source) {}

    SceneModel build()
    {
      Instance scene;
      instantiate(source.scene(), nullptr, scene, 0);
      buildScene(scene);
      for(const std::string& warning : source.warnings())
        builder.addWarning(warning);
      std::vector<std::string> files = source.files();
      files.insert(files.end(), importedFiles.begin(), importedFiles.end());
      builder.setFiles(files);
      return builder.finish();
    }

  private:
    [[noreturn]] void fail(const SceneXmlElement& element, const std::string& message) const
    {
      source.fail(element.file, element.line, message);
    }

    [[noreturn]] void fail(const ResolvedAttribute& attribute, const std::string& message) const
    {
      source.fail(attribute.file, attribute.source->line, message);
    }

    /** Resolves placeholders; a value that grows too long (Sets doubling each other) is an error. */
    std::string resolve(const SceneXmlAttribute& attribute, int file, const Scope& scope) const
    {
      std::optional<std::string> value = resolvePlaceholders(attribute.value, scope);
      if(!value)
        source.fail(file, attribute.line, "attribute '" + attribute.name + "' is longer than " + std::to_string(SceneLoader::maxValueLength) + " characters with its placeholders replaced");
      return std::move(*value);
    }

    static std::string describe(const SceneXmlElement& macro)
    {
      const SceneXmlAttribute* name = macro.attribute("name");
      return "<" + std::string(macro.type->name) + " name=\"" + (name ? name->value : std::string()) + "\">";
    }

    void addSet(const SceneXmlElement& set, Scope& scope)
    {
      const SceneXmlAttribute* name = set.attribute("name");
      const SceneXmlAttribute* value = set.attribute("value");
      if(!name || !value)
        fail(set, std::string("<Set> needs attribute '") + (name ? "value" : "name") + "'");
      const std::string variable = resolve(*name, set.file, scope);
      if(variable.empty())
        fail(set, "<Set> has an empty name");
      for(const auto& entry : scope.variables)
        if(entry.first == variable)
          return; // First wins.
      scope.variables.emplace_back(variable, resolve(*value, set.file, scope));
    }

    void instantiate(const SceneXmlElement& element, const Scope* parentScope, Instance& instance, int depth)
    {
      if(++instanceCount > SceneLoader::maxInstances)
        fail(element, "the scene instantiates more than " + std::to_string(SceneLoader::maxInstances) + " elements (macro blow-up?)");
      if(depth > SceneLoader::maxInstanceDepth)
        fail(element, "elements nested deeper than " + std::to_string(SceneLoader::maxInstanceDepth) + " levels through refs");
      instance.element = &element;
      instance.scope.parent = parentScope;

      for(const SceneXmlElement* current = &element;;)
      {
        instance.definitions.push_back(current);
        for(const SceneXmlElement& child : current->children)
          if(child.type->elementClass == C::set)
            addSet(child, instance.scope);
        const SceneXmlAttribute* ref = current->attribute("ref");
        if(!ref)
          break;
        const std::string name = resolve(*ref, current->file, instance.scope);
        const SceneXmlElement* macro = source.macro(*current->type, name);
        if(!macro)
          source.fail(current->file, ref->line, "ref to unknown <" + std::string(current->type->name) + " name=\"" + name + "\">");
        if(std::find(instance.definitions.begin(), instance.definitions.end(), macro) != instance.definitions.end())
        {
          std::string chain;
          for(std::size_t i = 1; i < instance.definitions.size(); ++i)
            chain += describe(*instance.definitions[i]) + " -> ";
          source.fail(current->file, ref->line, "ref loop: " + chain + describe(*macro));
        }
        if(std::find(activeMacros.begin(), activeMacros.end(), macro) != activeMacros.end())
          source.fail(current->file, ref->line, "ref loop: " + describe(*macro) + " is instantiated inside itself");
        if(static_cast<int>(instance.definitions.size()) > SceneLoader::maxRefChain)
          source.fail(current->file, ref->line, "a chain of more than " + std::to_string(SceneLoader::maxRefChain) + " refs");
        current = macro;
      }

      for(const SceneXmlElement* definition : instance.definitions)
        for(const SceneXmlAttribute& attribute : definition->attributes)
          if(attribute.name != "ref" && !instance.attribute(attribute.name.c_str()))
            instance.attributes.push_back({&attribute, definition->file, resolve(attribute, definition->file, instance.scope)});
      for(const char* required : element.type->required)
        if(!instance.attribute(required))
          fail(element, "<" + std::string(element.type->name) + "> needs attribute '" + required + "'");

      // The instance's children first; each class it (or an earlier macro) has skips the next macro's first one.
      std::vector<C> present;
      for(std::size_t k = 0; k < instance.definitions.size(); ++k)
      {
        std::vector<C> skipped;
        std::vector<C> added;
        for(const SceneXmlElement& child : instance.definitions[k]->children)
        {
          const C elementClass = child.type->elementClass;
          if(elementClass == C::set)
            continue;
          if(!SceneElementTable::isRepeatable(elementClass))
          {
            const bool overridden = std::find(present.begin(), present.end(), elementClass) != present.end();
            if(overridden && std::find(skipped.begin(), skipped.end(), elementClass) == skipped.end())
            {
              skipped.push_back(elementClass);
              continue;
            }
            if(!overridden && std::find(added.begin(), added.end(), elementClass) != added.end())
              source.fail(child.file, child.line, "more than one <" + std::string(child.type->name) + "> in " + instance.tag());
            added.push_back(elementClass);
          }
          instance.children.push_back(&child);
        }
        present.insert(present.end(), added.begin(), added.end());
      }

      if(element.type->text)
        for(const SceneXmlElement* definition : instance.definitions)
          if(definition->text.find_first_not_of(" \t\r\n") != std::string::npos)
          {
            instance.text = definition;
            break;
          }
    }

    /** Instantiates a child; the macros of its chain stay active while it is built. */
    struct ActiveMacros
    {
      ActiveMacros(std::vector<const SceneXmlElement*>& active, const Instance& instance) : active(active), count(instance.definitions.size() - 1)
      {
        active.insert(active.end(), instance.definitions.begin() + 1, instance.definitions.end());
      }
      ~ActiveMacros() { active.resize(active.size() - count); }
      std::vector<const SceneXmlElement*>& active;
      std::size_t count;
    };

    // Values of attributes.

    float number(const Instance& instance, const char* name, Q quantity, float defaultValue) const
    {
      const ResolvedAttribute* attribute = instance.attribute(name);
      if(!attribute)
        return defaultValue;
      const std::optional<float> value = SceneUnits::parse(attribute->value, quantity);
      if(!value)
      {
        const bool positive = quantity == Q::mass || quantity == Q::time;
        const std::string what = std::string(positive ? "positive " : "") + SceneUnits::name(quantity);
        fail(*attribute, "attribute '" + std::string(name) + "' of " + instance.tag() + ": '" + attribute->value + "' is not " + (std::string("aeiou").find(what.front()) != std::string::npos ? "an " : "a ") + what + (quantity == Q::number ? std::string() : " (units: " + SceneUnits::suffixes(quantity) + ")"));
      }
      return *value;
    }

    float nonNegative(const Instance& instance, const char* name, Q quantity, float defaultValue) const
    {
      const float value = number(instance, name, quantity, defaultValue);
      if(value < 0.f)
        fail(*instance.attribute(name), "attribute '" + std::string(name) + "' of " + instance.tag() + " must not be negative");
      return value;
    }

    int positiveInteger(const Instance& instance, const char* name) const
    {
      const ResolvedAttribute* attribute = instance.attribute(name);
      if(!attribute)
        return 0;
      int value = 0;
      const char* end = attribute->value.data() + attribute->value.size();
      const auto [last, error] = std::from_chars(attribute->value.data(), end, value);
      if(error != std::errc() || last != end || value <= 0)
        fail(*attribute, "attribute '" + std::string(name) + "' of " + instance.tag() + ": '" + attribute->value + "' is not a positive integer");
      return value;
    }

    bool boolean(const Instance& instance, const char* name, bool defaultValue) const
    {
      const ResolvedAttribute* attribute = instance.attribute(name);
      if(!attribute)
        return defaultValue;
      const std::optional<bool> value = SceneUnits::parseBool(attribute->value);
      if(!value)
        fail(*attribute, "attribute '" + std::string(name) + "' of " + instance.tag() + ": '" + attribute->value + "' is not a boolean (true/1/on, false/0/off)");
      return *value;
    }

    SceneColor color(const Instance& instance, const char* name, const SceneColor& defaultValue) const
    {
      const ResolvedAttribute* attribute = instance.attribute(name);
      if(!attribute)
        return defaultValue;
      const std::optional<SceneColor> value = SceneUnits::parseColor(attribute->value);
      if(!value)
        fail(*attribute, "attribute '" + std::string(name) + "' of " + instance.tag() + ": '" + attribute->value + "' is not a colour (#rgb, #rgba, #rrggbb, #rrggbbaa, rgb(r,g,b), rgba(r,g,b,a); r, g, b within [0, 255] or [0%, 100%], a within [0, 1])");
      return *value;
    }

    std::string childPath(const Context& context, const std::string& name) const
    {
      if(name.empty())
        return std::string();
      return context.path.empty() ? name : context.path + "." + name;
    }

    void registerPath(const std::string& path, ScenePathTarget target)
    {
      // As in SimRobot, names need not be unique; the first element with a path keeps it.
      if(!path.empty())
        builder.addPath(path, target);
    }

    /** T · R of an element from its Translation and Rotation children (their order does not matter). */
    Pose3f localPose(const Instance& instance, int depth)
    {
      Vector3f translation = Vector3f::Zero();
      Vector3f rotation = Vector3f::Zero();
      for(const SceneXmlElement* child : instance.children)
      {
        const C elementClass = child->type->elementClass;
        if(elementClass != C::translation && elementClass != C::rotation)
          continue;
        Instance pose;
        instantiate(*child, &instance.scope, pose, depth + 1);
        const Q quantity = elementClass == C::translation ? Q::length : Q::angle;
        Vector3f& target = elementClass == C::translation ? translation : rotation;
        target = Vector3f(number(pose, "x", quantity, 0.f), number(pose, "y", quantity, 0.f), number(pose, "z", quantity, 0.f));
      }
      return Pose3f(RotationMatrix::fromEulerAngles(rotation), translation);
    }

    // The elements.

    void buildScene(const Instance& scene)
    {
      SceneSettings& settings = builder.settings();
      settings.name = scene.name();
      settings.controller = scene.attribute("controller") ? scene.attribute("controller")->value : std::string();
      settings.backgroundColor = color(scene, "color", settings.backgroundColor);
      settings.stepLength = number(scene, "stepLength", Q::time, settings.stepLength);
      settings.gravity = number(scene, "gravity", Q::acceleration, settings.gravity);
      settings.bodyCollisions = boolean(scene, "bodyCollisions", settings.bodyCollisions);

      SceneObject object;
      object.kind = SceneObject::scene;
      object.name = settings.name;
      object.path = settings.name;
      object.variables = scene.scope.variables;
      object.location = location(*scene.element);
      const int index = builder.addObject(object);
      registerPath(object.path, {ScenePathTarget::object, index});
      Context context;
      context.object = index;
      context.path = object.path;
      ActiveMacros active(activeMacros, scene);
      buildChildren(scene, context, 0);
    }

    SceneLocation location(const SceneXmlElement& element) const
    {
      return {source.files()[element.file], element.line};
    }

    void buildChildren(const Instance& parent, const Context& context, int depth)
    {
      for(const SceneXmlElement* child : parent.children)
      {
        switch(child->type->elementClass)
        {
          case C::compound:
          case C::body:
            buildObject(*child, parent, context, depth + 1);
            break;
          case C::joint:
            buildJoint(*child, parent, context, depth + 1);
            break;
          case C::mass:
            buildMass(*child, parent, context, depth + 1);
            break;
          case C::geometry:
            buildGeometry(*child, parent, context, depth + 1);
            break;
          case C::appearance:
            buildAppearance(*child, parent, context, depth + 1);
            break;
          case C::light:
            buildLight(*child, parent, depth + 1);
            break;
          case C::sensor:
            buildSensor(*child, parent, context, depth + 1);
            break;
          default:
            break; // Read by the parent's own function (poses, axis, surface, material, lists).
        }
      }
    }

    void buildObject(const SceneXmlElement& element, const Instance& parent, const Context& context, int depth)
    {
      Instance instance;
      instantiate(element, &parent.scope, instance, depth);
      ActiveMacros active(activeMacros, instance);
      SceneObject object;
      object.kind = element.type->elementClass == C::body ? SceneObject::body : SceneObject::compound;
      object.name = instance.name();
      object.path = childPath(context, object.name);
      object.parent = context.object;
      object.joint = context.joint;
      object.localPose = context.frame * localPose(instance, depth);
      object.pose = context.objectPose * object.localPose;
      object.collideWithParent = boolean(instance, "collideWithParent", false);
      object.variables = instance.scope.variables;
      object.location = location(element);
      const int index = builder.addObject(object);
      registerPath(object.path, {ScenePathTarget::object, index});
      if(context.joint >= 0)
        builder.joint(context.joint).body = index;
      else
        builder.object(context.object).objects.push_back(index);

      Context inner;
      inner.object = index;
      inner.path = object.path.empty() ? context.path : object.path;
      inner.objectPose = object.pose;
      buildChildren(instance, inner, depth);

      if(object.kind == SceneObject::body)
      {
        const SceneObject& built = builder.current().objects()[index];
        const bool hasMass = std::any_of(built.masses.begin(), built.masses.end(), [this](int mass) { return builder.current().masses()[mass].kind != SceneMass::group; });
        if(!hasMass)
          fail(element, "<Body" + (object.name.empty() ? std::string() : " name=\"" + object.name + "\"") + "> needs at least one mass");
      }
    }

    void buildJoint(const SceneXmlElement& element, const Instance& parent, const Context& context, int depth)
    {
      Instance instance;
      instantiate(element, &parent.scope, instance, depth);
      ActiveMacros active(activeMacros, instance);
      SceneJoint joint;
      joint.kind = std::string(element.type->name) == "Slider" ? SceneJoint::slider : SceneJoint::hinge;
      joint.name = instance.name();
      joint.path = childPath(context, joint.name);
      joint.parent = context.object;
      joint.localPose = context.frame * localPose(instance, depth);
      joint.pose = context.objectPose * joint.localPose;
      joint.location = location(element);

      const SceneXmlElement* axisElement = nullptr;
      const SceneXmlElement* bodyElement = nullptr;
      for(const SceneXmlElement* child : instance.children)
        if(child->type->elementClass == C::axis)
          axisElement = child;
        else if(child->type->elementClass == C::body)
        {
          if(bodyElement)
            source.fail(child->file, child->line, "a second <Body> in " + instance.tag() + " (a joint moves one body)");
          bodyElement = child;
        }
      if(!axisElement)
        fail(element, instance.tag() + " needs an <Axis>");
      if(!bodyElement)
        fail(element, instance.tag() + " needs a <Body>");
      buildAxis(*axisElement, instance, joint, depth + 1);

      const int index = builder.addJoint(joint);
      registerPath(joint.path, {ScenePathTarget::joint, index});
      builder.object(context.object).joints.push_back(index);

      // Deflection init moves the child subtree about (or along) the axis through the anchor.
      Pose3f deflection;
      if(joint.kind == SceneJoint::hinge)
        deflection = Pose3f(RotationMatrix(Eigen::AngleAxisf(joint.init, joint.axis).toRotationMatrix()));
      else
        deflection = Pose3f(Vector3f(joint.axis * joint.init));
      Context inner = context;
      inner.path = joint.path.empty() ? context.path : joint.path;
      inner.frame = joint.localPose * deflection;
      inner.joint = index;
      inner.jointKind = joint.kind;
      buildObject(*bodyElement, instance, inner, depth + 1);
    }

    void buildAxis(const SceneXmlElement& element, const Instance& parent, SceneJoint& joint, int depth)
    {
      Instance axis;
      instantiate(element, &parent.scope, axis, depth);
      ActiveMacros active(activeMacros, axis);
      const Vector3f direction(number(axis, "x", Q::number, 0.f), number(axis, "y", Q::number, 0.f), number(axis, "z", Q::number, 0.f));
      if(direction.norm() < 1e-9f)
        fail(element, "<Axis> must not be zero");
      joint.axis = direction.normalized();
      const Q position = joint.kind == SceneJoint::hinge ? Q::angle : Q::length;
      for(const SceneXmlElement* child : axis.children)
      {
        Instance instance;
        instantiate(*child, &axis.scope, instance, depth + 1);
        if(child->type->elementClass == C::deflection)
        {
          joint.hasDeflection = true;
          joint.min = number(instance, "min", position, 0.f);
          joint.max = number(instance, "max", position, 0.f);
          joint.init = number(instance, "init", position, 0.f);
          joint.isActive = boolean(instance, "isActive", false);
          if(joint.min > joint.max)
            fail(*child, "<Deflection> min is greater than max");
        }
        else if(child->type->elementClass == C::motor)
        {
          const std::string type = child->type->name;
          SceneMotor& motor = joint.motor;
          if(type == "PT2Motor")
          {
            motor.kind = SceneMotor::pt2;
            motor.t = number(instance, "T", Q::number, 0.f);
            motor.damping = number(instance, "D", Q::number, 0.f);
            motor.gain = number(instance, "K", Q::number, 0.f);
            motor.pt2MaxVelocity = number(instance, "V", Q::number, 0.f);
            motor.pt2MaxForce = number(instance, "F", Q::number, 0.f);
          }
          else
          {
            motor.kind = type == "ServoMotor" ? SceneMotor::servo : SceneMotor::velocity;
            motor.maxVelocity = nonNegative(instance, "maxVelocity", joint.kind == SceneJoint::hinge ? Q::angularVelocity : Q::velocity, 0.f);
            motor.maxForce = nonNegative(instance, "maxForce", Q::force, 0.f);
            motor.p = number(instance, "p", Q::number, 0.f);
            motor.i = number(instance, "i", Q::number, 0.f);
            motor.d = number(instance, "d", Q::number, 0.f);
          }
        }
      }
    }

    void buildMass(const SceneXmlElement& element, const Instance& parent, const Context& context, int depth)
    {
      Instance instance;
      instantiate(element, &parent.scope, instance, depth);
      ActiveMacros active(activeMacros, instance);
      static const std::map<std::string, SceneMass::Kind> kinds = {{"Mass", SceneMass::group}, {"BoxMass", SceneMass::box}, {"SphereMass", SceneMass::sphere},
        {"CylinderMass", SceneMass::cylinder}, {"CapsuleMass", SceneMass::capsule}, {"InertiaMatrixMass", SceneMass::inertiaMatrix}};
      SceneMass mass;
      mass.kind = kinds.at(element.type->name);
      mass.name = instance.name();
      mass.body = context.object;
      mass.localPose = context.frame * localPose(instance, depth);
      mass.location = location(element);
      if(mass.kind != SceneMass::group)
        mass.value = number(instance, "value", Q::mass, 0.f);
      const float m = mass.value;
      switch(mass.kind)
      {
        case SceneMass::box:
        {
          mass.width = nonNegative(instance, "width", Q::length, 0.f);
          mass.height = nonNegative(instance, "height", Q::length, 0.f);
          mass.depth = nonNegative(instance, "depth", Q::length, 0.f);
          const float w2 = mass.width * mass.width, h2 = mass.height * mass.height, d2 = mass.depth * mass.depth;
          mass.inertia = Vector3f(m / 12.f * (w2 + h2), m / 12.f * (d2 + h2), m / 12.f * (d2 + w2)).asDiagonal();
          break;
        }
        case SceneMass::sphere:
          mass.radius = nonNegative(instance, "radius", Q::length, 0.f);
          mass.inertia = (Matrix3f::Identity() * (0.4f * m * mass.radius * mass.radius)).eval();
          break;
        case SceneMass::cylinder:
        {
          mass.radius = nonNegative(instance, "radius", Q::length, 0.f);
          mass.height = nonNegative(instance, "height", Q::length, 0.f);
          const float r2 = mass.radius * mass.radius, h2 = mass.height * mass.height;
          const float across = m * (3.f * r2 + h2) / 12.f;
          mass.inertia = Vector3f(across, across, 0.5f * m * r2).asDiagonal();
          break;
        }
        case SceneMass::capsule:
        {
          mass.radius = nonNegative(instance, "radius", Q::length, 0.f);
          mass.height = nonNegative(instance, "height", Q::length, 0.f);
          const float r = mass.radius;
          const float length = std::max(0.f, mass.height - 2.f * r); // The height includes the caps.
          const float cylinderVolume = pi * r * r * length;
          const float sphereVolume = 4.f / 3.f * pi * r * r * r;
          const float volume = cylinderVolume + sphereVolume;
          const float mc = volume > 0.f ? m * cylinderVolume / volume : m;
          const float ms = m - mc;
          const float along = 0.5f * mc * r * r + 0.4f * ms * r * r;
          const float across = mc * (3.f * r * r + length * length) / 12.f + ms * (0.4f * r * r + 0.25f * length * length + 0.375f * r * length);
          mass.inertia = Vector3f(across, across, along).asDiagonal();
          break;
        }
        case SceneMass::inertiaMatrix:
        {
          mass.centerOfMass = Vector3f(number(instance, "x", Q::length, 0.f), number(instance, "y", Q::length, 0.f), number(instance, "z", Q::length, 0.f));
          const float ixx = number(instance, "ixx", Q::inertia, 0.f), iyy = number(instance, "iyy", Q::inertia, 0.f), izz = number(instance, "izz", Q::inertia, 0.f);
          const float ixy = number(instance, "ixy", Q::inertia, 0.f), ixz = number(instance, "ixz", Q::inertia, 0.f), iyz = number(instance, "iyz", Q::inertia, 0.f);
          mass.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
          break;
        }
        default:
          break;
      }
      builder.object(context.object).masses.push_back(builder.addMass(mass));
      Context inner = context;
      inner.frame = mass.localPose;
      buildChildren(instance, inner, depth);
    }

    int buildMaterial(const SceneXmlElement& element, const Instance& parent, int depth)
    {
      Instance instance;
      instantiate(element, &parent.scope, instance, depth);
      ActiveMacros active(activeMacros, instance);
      SceneMaterial material;
      material.name = instance.name();
      if(!material.name.empty())
      {
        const int existing = builder.current().findMaterial(material.name);
        if(existing >= 0)
          return existing; // Every instance of a named material is the same material.
      }
      material.location = location(element);
      for(const SceneXmlElement* child : instance.children)
      {
        Instance friction;
        instantiate(*child, &instance.scope, friction, depth + 1);
        const std::string other = friction.attribute("material")->value;
        const float value = nonNegative(friction, "value", Q::number, 0.f);
        auto& list = std::string(child->type->name) == "Friction" ? material.friction : material.rollingFriction;
        list.emplace_back(other, value);
      }
      return builder.addMaterial(material);
    }

    /** The fields that geometries and appearances share: name, path, object, poses, dimensions, location. */
    template<typename Shape> void fillShape(Shape& shape, const SceneXmlElement& element, const Instance& instance, const Context& context, int depth)
    {
      shape.name = instance.name();
      shape.path = childPath(context, shape.name);
      shape.object = context.object;
      shape.localPose = context.frame * localPose(instance, depth);
      shape.pose = context.objectPose * shape.localPose;
      shape.width = nonNegative(instance, "width", Q::length, 0.f);
      shape.height = nonNegative(instance, "height", Q::length, 0.f);
      shape.depth = nonNegative(instance, "depth", Q::length, 0.f);
      shape.radius = nonNegative(instance, "radius", Q::length, 0.f);
      shape.location = location(element);
    }

    void buildGeometry(const SceneXmlElement& element, const Instance& parent, const Context& context, int depth)
    {
      Instance instance;
      instantiate(element, &parent.scope, instance, depth);
      ActiveMacros active(activeMacros, instance);
      static const std::map<std::string, SceneGeometry::Kind> kinds = {{"Geometry", SceneGeometry::group}, {"BoxGeometry", SceneGeometry::box},
        {"SphereGeometry", SceneGeometry::sphere}, {"CylinderGeometry", SceneGeometry::cylinder}, {"CapsuleGeometry", SceneGeometry::capsule}};
      SceneGeometry geometry;
      geometry.kind = kinds.at(element.type->name);
      fillShape(geometry, element, instance, context, depth);
      geometry.parent = context.geometry;
      geometry.hasColor = instance.attribute("color") != nullptr;
      geometry.color = color(instance, "color", geometry.color);
      for(const SceneXmlElement* child : instance.children)
        if(child->type->elementClass == C::material)
          geometry.material = buildMaterial(*child, instance, depth + 1);
      const int index = builder.addGeometry(geometry);
      registerPath(geometry.path, {ScenePathTarget::geometry, index});
      if(!context.inSensor)
        builder.object(context.object).geometries.push_back(index);
      Context inner = context;
      inner.frame = geometry.localPose;
      inner.geometry = index;
      buildChildren(instance, inner, depth);
    }

    SceneSurface buildSurface(const SceneXmlElement& element, const Instance& parent, int depth)
    {
      Instance instance;
      instantiate(element, &parent.scope, instance, depth);
      SceneSurface surface;
      surface.diffuseColor = color(instance, "diffuseColor", surface.diffuseColor);
      surface.ambientColor = color(instance, "ambientColor", surface.diffuseColor);
      surface.specularColor = color(instance, "specularColor", surface.specularColor);
      surface.emissionColor = color(instance, "emissionColor", surface.emissionColor);
      surface.shininess = number(instance, "shininess", Q::number, surface.shininess);
      if(surface.shininess < 0.f || surface.shininess > 128.f)
        fail(*instance.attribute("shininess"), "attribute 'shininess' of <Surface> must be in [0, 128]");
      if(const ResolvedAttribute* texture = instance.attribute("diffuseTexture"))
      {
        if(texture->value.empty())
          fail(*texture, "attribute 'diffuseTexture' of <Surface> is empty");
        surface.diffuseTexture = (std::filesystem::path(source.files()[texture->file]).parent_path() / texture->value).lexically_normal().string();
      }
      return surface;
    }

    std::vector<float> floats(const SceneXmlElement& element, const char* what)
    {
      std::vector<float> values;
      for(const Token& token : tokenize(element))
      {
        float value = 0.f;
        const char* begin = token.text.data() + (token.text.front() == '+' ? 1 : 0);
        const auto [end, error] = std::from_chars(begin, token.text.data() + token.text.size(), value);
        if(error != std::errc() || end != token.text.data() + token.text.size() || !std::isfinite(value))
          source.fail(element.file, token.line, "'" + std::string(token.text) + "' in <" + what + "> is not a number");
        values.push_back(value);
      }
      return values;
    }

    /** The faces of Triangles or Quads, as (vertex, normal) index pairs; checks every index. */
    void addFaces(const SceneXmlElement& element, bool quads, SceneMesh& mesh, bool withNormals, std::size_t normalCount)
    {
      const char* what = quads ? "Quads" : "Triangles";
      const std::vector<Token> tokens = tokenize(element);
      const std::size_t corners = quads ? 4 : 3;
      const std::size_t stride = corners * (withNormals ? 2 : 1);
      if(tokens.size() % stride != 0)
        source.fail(element.file, tokens.empty() ? element.line : tokens.back().line,
          "<" + std::string(what) + "> has " + std::to_string(tokens.size()) + " indices, not a multiple of " + std::to_string(stride) +
            (withNormals ? " (vertex and normal index per corner)" : ""));
      std::vector<int> indices(tokens.size());
      for(std::size_t i = 0; i < tokens.size(); ++i)
      {
        const Token& token = tokens[i];
        const auto [end, error] = std::from_chars(token.text.data(), token.text.data() + token.text.size(), indices[i]);
        if(error != std::errc() || end != token.text.data() + token.text.size())
          source.fail(element.file, token.line, "'" + std::string(token.text) + "' in <" + what + "> is not an index");
        const bool isNormal = withNormals && i % 2 == 1;
        const std::size_t limit = isNormal ? normalCount : mesh.vertices.size();
        if(indices[i] < 0 || static_cast<std::size_t>(indices[i]) >= limit)
          source.fail(element.file, token.line, std::string(isNormal ? "normal" : "vertex") + " index " + std::to_string(indices[i]) + " in <" + what + "> is out of range (" + std::to_string(limit) + (isNormal ? " normals)" : " vertices)"));
      }
      for(std::size_t face = 0; face < tokens.size(); face += stride)
      {
        int vertex[4] = {0, 0, 0, 0};
        int normal[4] = {0, 0, 0, 0};
        for(std::size_t corner = 0; corner < corners; ++corner)
        {
          vertex[corner] = indices[face + corner * (withNormals ? 2 : 1)];
          normal[corner] = withNormals ? indices[face + corner * 2 + 1] : vertex[corner];
        }
        mesh.triangles.push_back({{vertex[0], vertex[1], vertex[2]}, {normal[0], normal[1], normal[2]}});
        if(quads)
          mesh.triangles.push_back({{vertex[2], vertex[3], vertex[0]}, {normal[2], normal[3], normal[0]}});
      }
    }

    int buildMesh(const Instance& appearance, int depth)
    {
      const SceneXmlElement* vertices = nullptr;
      const SceneXmlElement* normals = nullptr;
      const SceneXmlElement* texCoords = nullptr;
      std::vector<std::pair<const SceneXmlElement*, bool>> faces;
      float scale = 1.f;
      std::vector<const void*> key;
      for(const SceneXmlElement* child : appearance.children)
      {
        const C elementClass = child->type->elementClass;
        if(elementClass != C::vertices && elementClass != C::normals && elementClass != C::texCoords && elementClass != C::triangles && elementClass != C::quads)
          continue;
        Instance list;
        instantiate(*child, &appearance.scope, list, depth + 1);
        if(!list.text)
          fail(*child, list.tag() + " is empty");
        if(elementClass == C::vertices)
        {
          vertices = list.text;
          if(const ResolvedAttribute* unit = list.attribute("unit"))
          {
            const std::optional<float> unitScale = SceneUnits::lengthScale(unit->value);
            if(!unitScale)
              fail(*unit, "attribute 'unit' of <Vertices>: '" + unit->value + "' is not a length unit (mm, cm, dm, m, km)");
            scale = *unitScale;
          }
        }
        else if(elementClass == C::normals)
          normals = list.text;
        else if(elementClass == C::texCoords)
          texCoords = list.text;
        else
          faces.emplace_back(list.text, elementClass == C::quads);
        key.push_back(list.text);
        key.push_back(reinterpret_cast<const void*>(static_cast<std::uintptr_t>(elementClass)));
      }
      if(!vertices)
        fail(*appearance.element, "<ComplexAppearance> needs <Vertices>");
      if(faces.empty())
        fail(*appearance.element, "<ComplexAppearance> needs <Triangles> or <Quads>");
      const auto cached = meshes.find({key, scale});
      if(cached != meshes.end())
        return cached->second;

      SceneMesh mesh;
      const std::vector<float> vertexValues = floats(*vertices, "Vertices");
      if(vertexValues.empty())
        source.fail(vertices->file, vertices->textLine, "<Vertices> is empty");
      if(vertexValues.size() % 3 != 0)
        source.fail(vertices->file, vertices->textLine, "<Vertices> has " + std::to_string(vertexValues.size()) + " numbers, not a multiple of 3");
      for(std::size_t i = 0; i < vertexValues.size(); i += 3)
        mesh.vertices.emplace_back(vertexValues[i] * scale, vertexValues[i + 1] * scale, vertexValues[i + 2] * scale);
      if(normals)
      {
        const std::vector<float> normalValues = floats(*normals, "Normals");
        if(normalValues.size() % 3 != 0)
          source.fail(normals->file, normals->textLine, "<Normals> has " + std::to_string(normalValues.size()) + " numbers, not a multiple of 3");
        for(std::size_t i = 0; i < normalValues.size(); i += 3)
        {
          const Vector3f normal(normalValues[i], normalValues[i + 1], normalValues[i + 2]);
          mesh.normals.push_back(normal.norm() > 0.f ? Vector3f(normal.normalized()) : Vector3f::UnitZ());
        }
      }
      if(texCoords)
      {
        const std::vector<float> values = floats(*texCoords, "TexCoords");
        if(values.size() != 2 * mesh.vertices.size())
          source.fail(texCoords->file, texCoords->textLine, "<TexCoords> has " + std::to_string(values.size()) + " numbers for " + std::to_string(mesh.vertices.size()) + " vertices (2 per vertex)");
        for(std::size_t i = 0; i < values.size(); i += 2)
          mesh.texCoords.emplace_back(values[i], values[i + 1]);
      }
      for(const auto& [element, quads] : faces)
        addFaces(*element, quads, mesh, normals != nullptr, mesh.normals.size());
      if(!normals)
      {
        // Smooth normals: the average of the normals of the faces around each vertex.
        mesh.smoothNormals = true;
        mesh.normals.assign(mesh.vertices.size(), Vector3f::Zero());
        for(const SceneMesh::Triangle& triangle : mesh.triangles)
        {
          const Vector3f& a = mesh.vertices[triangle.vertices[0]];
          const Vector3f normal = (mesh.vertices[triangle.vertices[1]] - a).cross(mesh.vertices[triangle.vertices[2]] - a);
          if(normal.norm() > 0.f)
            for(const int vertex : triangle.vertices)
              mesh.normals[vertex] += normal.normalized();
        }
        for(Vector3f& normal : mesh.normals)
          normal = normal.norm() > 0.f ? Vector3f(normal.normalized()) : Vector3f::UnitZ();
      }
      const int index = builder.addMesh(std::move(mesh));
      meshes.emplace(std::make_pair(key, scale), index);
      return index;
    }

    /** The mesh of a <MeshAppearance>: its file, relative to the file that names it, imported once per file and unit. */
    int importMesh(const Instance& appearance)
    {
      const ResolvedAttribute& href = *appearance.attribute("href");
      if(href.value.empty())
        fail(href, "attribute 'href' of <MeshAppearance> is empty");
      const std::string path = (std::filesystem::path(source.files()[href.file]).parent_path() / href.value).lexically_normal().string();
      float scale = 1.f;
      if(const ResolvedAttribute* unit = appearance.attribute("unit"))
      {
        const std::optional<float> unitScale = SceneUnits::lengthScale(unit->value);
        if(!unitScale)
          fail(*unit, "attribute 'unit' of <MeshAppearance>: '" + unit->value + "' is not a length unit (mm, cm, dm, m, km)");
        scale = *unitScale;
      }
      const auto cached = importedMeshes.find({path, scale});
      if(cached != importedMeshes.end())
        return cached->second;
      try
      {
        MeshFileImporter::Result imported = MeshFileImporter::import(path, scale, source.fileReader());
        const int index = builder.addMesh(std::move(imported.mesh));
        importedMeshes.emplace(std::make_pair(path, scale), index);
        importedFiles.push_back(path);
        return index;
      }
      catch(const MeshFileImporter::Error& error)
      {
        fail(href, error.what());
      }
    }

    void buildAppearance(const SceneXmlElement& element, const Instance& parent, const Context& context, int depth)
    {
      Instance instance;
      instantiate(element, &parent.scope, instance, depth);
      ActiveMacros active(activeMacros, instance);
      static const std::map<std::string, SceneAppearance::Kind> kinds = {{"Appearance", SceneAppearance::group}, {"BoxAppearance", SceneAppearance::box},
        {"SphereAppearance", SceneAppearance::sphere}, {"CylinderAppearance", SceneAppearance::cylinder}, {"CapsuleAppearance", SceneAppearance::capsule},
        {"ComplexAppearance", SceneAppearance::complex}, {"MeshAppearance", SceneAppearance::complex}};
      SceneAppearance appearance;
      appearance.kind = kinds.at(element.type->name);
      fillShape(appearance, element, instance, context, depth);
      appearance.parent = context.appearance;
      for(const SceneXmlElement* child : instance.children)
        if(child->type->elementClass == C::surface)
        {
          appearance.hasSurface = true;
          appearance.surface = buildSurface(*child, instance, depth + 1);
        }
      if(appearance.kind != SceneAppearance::group && !appearance.hasSurface)
        fail(element, instance.tag() + " needs a <Surface>");
      if(std::string(element.type->name) == "MeshAppearance")
        appearance.mesh = importMesh(instance);
      else if(appearance.kind == SceneAppearance::complex)
        appearance.mesh = buildMesh(instance, depth);
      const int index = builder.addAppearance(appearance);
      registerPath(appearance.path, {ScenePathTarget::appearance, index});
      if(context.appearance >= 0)
        builder.appearance(context.appearance).children.push_back(index);
      else
        builder.object(context.object).appearances.push_back(index);
      Context inner = context;
      inner.frame = appearance.localPose;
      inner.appearance = index;
      buildChildren(instance, inner, depth);
    }

    void buildLight(const SceneXmlElement& element, const Instance& parent, int depth)
    {
      Instance instance;
      instantiate(element, &parent.scope, instance, depth);
      const std::string type = element.type->name;
      SceneLight light;
      light.kind = type == "DirLight" ? SceneLight::directional : type == "SpotLight" ? SceneLight::spot
                                                                                      : SceneLight::point;
      light.location = location(element);
      light.diffuseColor = color(instance, "diffuseColor", light.diffuseColor);
      light.ambientColor = color(instance, "ambientColor", light.ambientColor);
      light.specularColor = color(instance, "specularColor", light.specularColor);
      if(light.kind == SceneLight::directional)
      {
        const Vector3f direction(number(instance, "x", Q::number, 0.f), number(instance, "y", Q::number, 0.f), number(instance, "z", Q::number, 1.f));
        if(direction.norm() < 1e-9f)
          fail(element, "<DirLight> direction must not be zero");
        light.direction = direction.normalized();
      }
      else
      {
        light.position = Vector3f(number(instance, "x", Q::length, 0.f), number(instance, "y", Q::length, 0.f), number(instance, "z", Q::length, 0.f));
        light.constantAttenuation = nonNegative(instance, "constantAttenuation", Q::number, 1.f);
        light.linearAttenuation = nonNegative(instance, "linearAttenuation", Q::number, 0.f);
        light.quadraticAttenuation = nonNegative(instance, "quadraticAttenuation", Q::number, 0.f);
      }
      if(light.kind == SceneLight::spot)
      {
        const Vector3f direction(number(instance, "dirX", Q::number, 0.f), number(instance, "dirY", Q::number, 0.f), number(instance, "dirZ", Q::number, -1.f));
        if(direction.norm() < 1e-9f)
          fail(element, "<SpotLight> direction must not be zero");
        light.direction = direction.normalized();
        light.cutoff = number(instance, "cutoff", Q::angle, 0.f);
      }
      builder.addLight(light);
    }

    void buildSensor(const SceneXmlElement& element, const Instance& parent, const Context& context, int depth)
    {
      Instance instance;
      instantiate(element, &parent.scope, instance, depth);
      ActiveMacros active(activeMacros, instance);
      static const std::map<std::string, SceneSensor::Kind> kinds = {{"Camera", SceneSensor::camera}, {"ObjectSegmentedImageSensor", SceneSensor::objectSegmentedImage},
        {"DepthImageSensor", SceneSensor::depthImage}, {"SingleDistanceSensor", SceneSensor::singleDistance}, {"ApproxDistanceSensor", SceneSensor::approxDistance},
        {"CollisionSensor", SceneSensor::collision}, {"Gyroscope", SceneSensor::gyroscope}, {"Accelerometer", SceneSensor::accelerometer}};
      SceneSensor sensor;
      sensor.kind = kinds.at(element.type->name);
      sensor.name = instance.name();
      sensor.path = childPath(context, sensor.name);
      sensor.object = context.object;
      sensor.localPose = context.frame * localPose(instance, depth);
      sensor.pose = context.objectPose * sensor.localPose;
      sensor.imageWidth = positiveInteger(instance, "imageWidth");
      sensor.imageHeight = positiveInteger(instance, "imageHeight");
      sensor.angleX = nonNegative(instance, "angleX", Q::angle, 0.f);
      sensor.angleY = nonNegative(instance, "angleY", Q::angle, 0.f);
      sensor.min = nonNegative(instance, "min", Q::length, 0.f);
      sensor.max = nonNegative(instance, "max", Q::length, 0.f);
      sensor.location = location(element);
      const int index = builder.addSensor(sensor);
      registerPath(sensor.path, {ScenePathTarget::sensor, index});
      builder.object(context.object).sensors.push_back(index);
      Context inner = context;
      inner.frame = sensor.localPose;
      inner.inSensor = true;
      buildChildren(instance, inner, depth);
    }

    const SceneSource& source;
    SceneModelBuilder builder;
    std::size_t instanceCount = 0;
    std::vector<const SceneXmlElement*> activeMacros;
    std::map<std::pair<std::vector<const void*>, float>, int> meshes;
    std::map<std::pair<std::string, float>, int> importedMeshes;
    std::vector<std::string> importedFiles;
  };
}

SceneModel SceneLoader::load(const std::string& path, const SceneSource::FileReader& reader)
{
  const SceneSource source(path, reader);
  return Instantiator(source).build();
}
