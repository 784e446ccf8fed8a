#!/usr/bin/env python3
"""An sros2 policy file -> one enclave's DDS permissions.xml (for create_keystore.sh).

The translation is sros2's (sros2/policy/templates/dds/permissions.xsl), in the standard
library only (sros2 needs lxml): a grant named after the enclave for subject CN=<enclave>, valid
while the enclave's certificate is; a deny rule, then an allow rule, each with the policy's
profiles mangled to DDS topic names as rmw does (topics rt/<fqn>; a service's requester publishes
rq/<fqn>Request and reads rr/<fqn>Reply, its server the reverse; actions their three services and
two topics); an allow rule for ros_discovery_info (rmw_fastrtps's graph topic, which afford's
runtime publishes too); default DENY. Names resolve as rcl does: /abs, ~private (node's), relative
(profile's namespace).

  policy_permissions.py list POLICY
  policy_permissions.py permissions POLICY|default ENCLAVE DOMAIN NOT_BEFORE NOT_AFTER
"""
import sys
import xml.etree.ElementInclude as ElementInclude
import xml.etree.ElementTree as ET
from xml.sax.saxutils import escape

# sros2/policy/defaults/policy.xml: everything allowed (create_enclave's wildcard permissions).
DEFAULT_POLICY = """<policy version="0.2.0"><enclaves><enclave path="/"><profiles>
<profile ns="/" node="default">
<topics publish="ALLOW" subscribe="ALLOW"><topic>/*</topic></topics>
<services reply="ALLOW" request="ALLOW"><service>/*</service></services>
<actions call="ALLOW" execute="ALLOW"><action>/*</action></actions>
</profile></profiles></enclave></enclaves></policy>"""


def fail(message):
    print(f"policy_permissions.py: {message}", file=sys.stderr)
    sys.exit(1)


def load(path):
    try:
        tree = ET.parse(path)
        root = tree.getroot()
        ElementInclude.include(root, base_url=path)
    except (ET.ParseError, OSError, ElementInclude.FatalIncludeError) as e:
        fail(f"{path}: {e}")
    if root.tag != "policy" or root.find("enclaves") is None:
        fail(f"{path}: not an sros2 policy (expected <policy><enclaves>...)")
    return root


def resolve(name, ns, node):
    ns = ns if ns.endswith("/") else ns + "/"
    if name.startswith("/"):
        return name
    if name.startswith("~"):
        return ns + node + name[1:]
    return ns + name


def rules(profile, qualifier):
    """(publish, subscribe) DDS topic names that `profile` gives `qualifier` (ALLOW or DENY)."""
    return rules_of(profile, profile.get("ns", "/"), profile.get("node", ""), qualifier)


def rules_of(profile, ns, node, qualifier):
    pub, sub = [], []
    for group in profile:
        if group.tag == "profile":  # an xi:include of a shared <profile> fragment (sros2's common/)
            p, s = rules_of(group, ns, node, qualifier)
            pub += p
            sub += s
            continue
        names = [resolve((e.text or "").strip(), ns, node) for e in group]
        def wants(attr):
            return group.get(attr) == qualifier
        if group.tag == "topics":
            if wants("publish"): pub += ["rt" + n for n in names]
            if wants("subscribe"): sub += ["rt" + n for n in names]
        elif group.tag == "services":
            if wants("request"):
                pub += ["rq" + n + "Request" for n in names]
                sub += ["rr" + n + "Reply" for n in names]
            if wants("reply"):
                pub += ["rr" + n + "Reply" for n in names]
                sub += ["rq" + n + "Request" for n in names]
        elif group.tag == "actions":
            services = ["cancel_goal", "get_result", "send_goal"]
            requests = ["rq" + n + "/_action/" + s + "Request" for n in names for s in services]
            replies = ["rr" + n + "/_action/" + s + "Reply" for n in names for s in services]
            topics = ["rt" + n + "/_action/" + t for n in names for t in ("feedback", "status")]
            if wants("call"):
                pub += requests
                sub += replies + topics
            if wants("execute"):
                pub += replies + topics
                sub += requests
    return pub, sub


def rule_xml(kind, domain, pub, sub):
    out = [f"    <{kind}>", f"      <domains>\n        <id>{domain}</id>\n      </domains>"]
    for tag, topics in (("publish", pub), ("subscribe", sub)):
        if topics:
            out.append(f"      <{tag}>\n        <topics>")
            out += [f"          <topic>{escape(t)}</topic>" for t in sorted(set(topics))]
            out.append(f"        </topics>\n      </{tag}>")
    out.append(f"    </{kind}>")
    return "\n".join(out)


def permissions(policy, enclave, domain, not_before, not_after):
    if policy == "default":
        root = ET.fromstring(DEFAULT_POLICY)
        root.find("enclaves/enclave").set("path", enclave)
    else:
        root = load(policy)
    found = [e for e in root.iter("enclave") if e.get("path") == enclave]
    if not found:
        fail(f"{policy}: no enclave '{enclave}'")
    name = escape(enclave)
    out = ['<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
           'xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">',
           "  <permissions>"]
    for profiles in found[0].findall("profiles"):
        out += [f'  <grant name="{name}">', f"    <subject_name>CN={name}</subject_name>",
                f"    <validity>\n      <not_before>{not_before}</not_before>\n"
                f"      <not_after>{not_after}</not_after>\n    </validity>"]
        for kind, qualifier in (("deny_rule", "DENY"), ("allow_rule", "ALLOW")):
            pub, sub = [], []
            for profile in profiles.findall("profile"):
                p, s = rules(profile, qualifier)
                pub += p
                sub += s
            if pub or sub:
                out.append(rule_xml(kind, domain, pub, sub))
        out.append(rule_xml("allow_rule", domain, ["ros_discovery_info"], ["ros_discovery_info"]))
        out += ["    <default>DENY</default>", "  </grant>"]
    out += ["  </permissions>", "</dds>"]
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) == 2 and argv[0] == "list":
        for e in load(argv[1]).iter("enclave"):
            print(e.get("path", ""))
    elif len(argv) == 6 and argv[0] == "permissions":
        sys.stdout.write(permissions(*argv[1:]))
    else:
        fail(__doc__.strip().splitlines()[-2].strip() + " | " + __doc__.strip().splitlines()[-1].strip())


if __name__ == "__main__":
    main(sys.argv[1:])
