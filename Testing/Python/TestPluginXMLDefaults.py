# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""The plugin's server-manager XML agrees with the C++ classes.

Plain Python (no ParaView session):

    PYTHONPATH=<build>/lib/python3.11/site-packages:/usr/lib/python3/dist-packages \\
        /usr/bin/python3 TestPluginXMLDefaults.py [--hints] Plugin/DelaunayMLS.xml

For every SourceProxy: its class exists in the delaunaymls package; every
property command is a setter of that class with a matching getter; the XML
default equals the default of a newly created C++ object and lies inside the
property's range, enumeration or boolean domain; each enumeration value is
accepted by the setter. (pvpython cannot see the C++ defaults: creating a proxy
pushes the XML defaults onto the object.) With --hints: the per-port display
hints name existing ports, and <Representation> is not given a representation
type such as "Points" (ParaView then cannot show that port).
"""
import math
import os
import sys
import xml.etree.ElementTree as ElementTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dmls_testing  # noqa: E402
import delaunaymls  # noqa: E402

checker = dmls_testing.Checker("TestPluginXMLDefaults")


def numbers(text):
    return [float(word) for word in text.split()] if text else []


def check_property(proxy_name, cls, element):
    name = element.get("name")
    label = "%s.%s" % (proxy_name, name)
    command = element.get("command", "")
    if not checker.check(command.startswith("Set") and hasattr(cls, command),
                         "%s: command %r is a method of %s" % (label, command, cls.__name__)):
        return
    getter = "Get" + command[3:]
    if not checker.check(hasattr(cls, getter), "%s: %s has the getter %s" % (label, cls.__name__, getter)):
        return
    defaults = numbers(element.get("default_values"))
    checker.check(len(defaults) == int(element.get("number_of_elements", "1")) == 1,
                  "%s: one element with one default value" % label)
    if not defaults:
        return
    default = defaults[0]
    actual = float(getattr(cls(), getter)())
    checker.check(math.isclose(actual, default), "%s: XML default %r equals the C++ default %r"
                  % (label, default, actual))
    for domain in element:
        if domain.tag in ("DoubleRangeDomain", "IntRangeDomain"):
            low = float(domain.get("min", "-inf"))
            high = float(domain.get("max", "inf"))
            checker.check(low <= default <= high, "%s: default %r in [%r, %r]" % (label, default, low, high))
        elif domain.tag == "EnumerationDomain":
            values = [int(entry.get("value")) for entry in domain.findall("Entry")]
            checker.check(int(default) in values, "%s: default %r among the entries %s" % (label, default, values))
            for value in values:
                algorithm = cls()
                getattr(algorithm, command)(value)
                checker.check(getattr(algorithm, getter)() == value,
                              "%s: entry %d survives %s/%s" % (label, value, command, getter))
        elif domain.tag == "BooleanDomain":
            checker.check(default in (0.0, 1.0), "%s: boolean default %r" % (label, default))


# Representation types of a render view's geometry representation: the values
# of a <RepresentationType> hint. A <Representation> hint names a proxy of the
# "representations" group instead, and ParaView fails to show the port when
# that proxy does not exist.
REPRESENTATION_TYPES = {"Points", "Surface", "Wireframe", "Outline", "Surface With Edges", "Point Gaussian",
                        "Feature Edges", "3D Glyphs", "Slice", "Volume"}


def check_hints(root):
    """Every per-port display hint of every proxy is well formed."""
    for proxy in root.findall("./ProxyGroup/SourceProxy"):
        name = proxy.get("name")
        ports = {int(p.get("index")) for p in proxy.findall("OutputPort")} or {0}
        for hint in proxy.findall("./Hints/*"):
            if hint.tag not in ("Representation", "RepresentationType"):
                continue
            port = int(hint.get("port", "0"))
            checker.check(port in ports, "%s: <%s port=%d> names an output port" % (name, hint.tag, port))
            kind = hint.get("type")
            if hint.tag == "Representation":
                checker.check(kind not in REPRESENTATION_TYPES,
                              "%s: <Representation type=%r port=%d> names a representation proxy, not a "
                              "representation type (that is <RepresentationType>)" % (name, kind, port))
            else:
                checker.check(kind in REPRESENTATION_TYPES,
                              "%s: <RepresentationType type=%r port=%d> is a representation type" % (name, kind, port))


def main():
    if sys.argv[1] == "--hints":
        check_hints(ElementTree.parse(sys.argv[2]).getroot())
        checker.finish()
    xml_file = sys.argv[1]
    root = ElementTree.parse(xml_file).getroot()
    proxies = root.findall("./ProxyGroup/SourceProxy")
    checker.check(len(proxies) == 4, "the XML defines 4 source proxies (%d)" % len(proxies))
    for proxy in proxies:
        proxy_name, class_name = proxy.get("name"), proxy.get("class")
        cls = getattr(delaunaymls, class_name, None)
        if not checker.check(cls is not None, "%s: class %s is in the delaunaymls package" % (proxy_name, class_name)):
            continue
        properties = [e for e in proxy if e.tag in ("IntVectorProperty", "DoubleVectorProperty")]
        print("%s (%s): %d properties" % (proxy_name, class_name, len(properties)))
        for element in properties:
            check_property(proxy_name, cls, element)
        ports = {int(p.get("index")): p.get("name") for p in proxy.findall("OutputPort")}
        expected = cls().GetNumberOfOutputPorts()
        if ports:
            checker.check(sorted(ports) == list(range(expected)),
                          "%s: OutputPort indices %s match the %d ports of %s"
                          % (proxy_name, sorted(ports), expected, class_name))
        else:
            checker.check(expected == 1, "%s: no OutputPort element, one port" % proxy_name)
        inputs = [e for e in proxy if e.tag == "InputProperty"]
        expected_inputs = cls().GetNumberOfInputPorts()
        indices = sorted(int(e.get("port_index", "0")) for e in inputs)
        checker.check(indices == list(range(expected_inputs)),
                      "%s: InputProperty port indices %s match the %d input ports"
                      % (proxy_name, indices, expected_inputs))
        grouped = {p.get("name") for group in proxy.findall("PropertyGroup") for p in group.findall("Property")}
        names = {e.get("name") for e in properties}
        if grouped:
            checker.check(grouped <= names, "%s: property groups name existing properties (unknown %s)"
                          % (proxy_name, sorted(grouped - names)))
    checker.finish()


if __name__ == "__main__":
    main()
