#!/usr/bin/env bash
# Makes (or extends) a DDS Security keystore for afford, with the layout, defaults and file
# formats of ROS 2's sros2 (`ros2 security create_keystore`, `create_enclave`, `create_permission`),
# using only openssl and python3's standard library:
#
#   KEYSTORE/public/ca.cert.pem                 self-signed CA (EC prime256v1, CN=sros2CA, 10 years)
#   KEYSTORE/public/{identity,permissions}_ca.cert.pem -> ca.cert.pem
#   KEYSTORE/private/ca.key.pem                 the CA's key (keep it off the robot)
#   KEYSTORE/private/{identity,permissions}_ca.key.pem -> ca.key.pem
#   KEYSTORE/enclaves/governance.{xml,p7s}      sros2's default governance, signed by the CA
#   KEYSTORE/enclaves/<enclave>/cert.pem, key.pem   the enclave's identity (CN=<enclave>)
#   KEYSTORE/enclaves/<enclave>/{identity_ca.cert.pem,permissions_ca.cert.pem,governance.p7s}
#                                                   relative links to the files above
#   KEYSTORE/enclaves/<enclave>/permissions.{xml,p7s}  its grant, from a policy, signed by the CA
#
# Usage: create_keystore.sh [--domain ID] [--policy POLICY.xml]... KEYSTORE [ENCLAVE]...
#   ENCLAVE   an enclave path such as /afford or /robot/camera; it gets sros2's default policy
#             (publish, subscribe, serve and call everything) unless a policy names it.
#   --policy  an sros2 policy file (<policy><enclaves><enclave path=...><profiles>...): every
#             enclave in it is made, with permissions for exactly its topics and services.
#   --domain  the DDS domain the governance and permissions are for (default $ROS_DOMAIN_ID, else 0).
# Like sros2, an existing CA, governance and enclave key are kept (run it again to add enclaves
# or to re-issue permissions); permissions are rewritten from the policy every time.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
die() { echo "create_keystore.sh: $*" >&2; exit 1; }
usage() { sed -n '/^# Usage:/,/^# Like sros2/p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }

domain=${ROS_DOMAIN_ID:-0}
policies=()
positional=()
while (($#)); do
  case $1 in
    --domain) (($# >= 2)) || die "--domain needs a domain id"; domain=$2; shift 2 ;;
    --policy) (($# >= 2)) || die "--policy needs a file"; policies+=("$2"); shift 2 ;;
    -h|--help) usage ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *) positional+=("$1"); shift ;;
  esac
done
((${#positional[@]} >= 1)) || usage
keystore=${positional[0]}
enclaves=("${positional[@]:1}")
[[ $domain =~ ^[0-9]+$ ]] && ((domain <= 232)) || die "domain id '$domain' is not 0..232"
command -v openssl >/dev/null || die "openssl is not installed (apt-get install openssl)"
command -v python3 >/dev/null || die "python3 is not installed"

# ROS 2 enclave names are absolute namespaces (rcl's validate_namespace rules).
valid_enclave() { [[ $1 == / || $1 =~ ^(/[A-Za-z_][A-Za-z0-9_]*)+$ ]]; }
for e in "${enclaves[@]}"; do valid_enclave "$e" || die "'$e' is not an enclave name (an absolute ROS namespace such as /afford)"; done
for p in "${policies[@]}"; do [[ -r $p ]] || die "policy file '$p' cannot be read"; done

# Enclaves named by the policies (also checks each policy parses), and which policy names each.
declare -A policy_of=()
for p in "${policies[@]}"; do
  names=$(python3 "$here/policy_permissions.py" list "$p") || die "policy file '$p' is not a valid sros2 policy"
  while IFS= read -r e; do
    [[ -n $e ]] || continue
    valid_enclave "$e" || die "policy '$p': '$e' is not an enclave name"
    policy_of[$e]=$p
  done <<<"$names"
done
for e in "${!policy_of[@]}"; do
  [[ " ${enclaves[*]} " == *" $e "* ]] || enclaves+=("$e")
done

# A random positive 128-bit serial, as cryptography's x509.random_serial_number().
serial() { echo "0x$(openssl rand -hex 1 | sed 's/^[89a-f]/7/')$(openssl rand -hex 15)"; }
# openssl -subj separates fields with '/': an enclave's slashes are escaped.
subject_cn() { printf '/CN=%s' "${1//\//\\/}"; }
new_key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -pkeyopt ec_param_enc:named_curve -out "$1" 2>/dev/null; chmod 600 "$1"; }
# S/MIME, detached, text/plain: what sros2 writes and Fast DDS's Access-Permissions plugin reads.
sign() { openssl smime -sign -text -md sha256 -in "$1" -out "$2.tmp" -signer "$keystore/public/permissions_ca.cert.pem" -inkey "$keystore/private/permissions_ca.key.pem" && mv "$2.tmp" "$2"; }
iso_date() { date -u -d "$(openssl x509 -noout "-$1" -in "$2" | cut -d= -f2)" +%Y-%m-%dT%H:%M:%S; }

mkdir -p "$keystore/public" "$keystore/private" "$keystore/enclaves"
chmod 700 "$keystore/private"

# --- the CA (one for identities and permissions, as sros2) -------------------------------------
if ! [[ -f $keystore/public/ca.cert.pem && -f $keystore/private/ca.key.pem ]]; then
  new_key "$keystore/private/ca.key.pem.tmp"
  openssl req -x509 -new -key "$keystore/private/ca.key.pem.tmp" -subj /CN=sros2CA -days 3650 -sha256 \
    -set_serial "$(serial)" -addext basicConstraints=critical,CA:TRUE,pathlen:1 \
    -out "$keystore/public/ca.cert.pem.tmp" 2>/dev/null || die "openssl could not make the CA certificate"
  mv "$keystore/private/ca.key.pem.tmp" "$keystore/private/ca.key.pem"
  mv "$keystore/public/ca.cert.pem.tmp" "$keystore/public/ca.cert.pem"
  echo "created the CA: $keystore/public/ca.cert.pem"
fi
for kind in identity permissions; do
  ln -sfn ca.cert.pem "$keystore/public/${kind}_ca.cert.pem"
  ln -sfn ca.key.pem "$keystore/private/${kind}_ca.key.pem"
done

# --- governance: sros2's default, for this domain ----------------------------------------------
gov=$keystore/enclaves/governance.xml
if [[ ! -f $gov ]]; then
  sed "s|<id>0</id>|<id>$domain</id>|" "$here/governance.xml" >"$gov.tmp" && mv "$gov.tmp" "$gov"
fi
[[ -f $keystore/enclaves/governance.p7s ]] || sign "$gov" "$keystore/enclaves/governance.p7s" \
  || die "openssl could not sign $gov"
gov_domain=$(sed -n 's|.*<id>\([0-9]*\)</id>.*|\1|p' "$gov" | head -n1)
# Permissions for another domain than the governance's would be refused by every participant.
[[ $gov_domain == "$domain" ]] || die "the keystore's governance is for domain $gov_domain, not $domain: pass --domain $gov_domain, or delete $keystore/enclaves/governance.* to remake it"

# --- enclaves ----------------------------------------------------------------------------------
for e in "${enclaves[@]}"; do
  rel=${e#/}
  dir=$keystore/enclaves${rel:+/$rel}
  mkdir -p "$dir"
  up=$(realpath --relative-to="$dir" "$keystore")
  ln -sfn "$up/public/identity_ca.cert.pem" "$dir/identity_ca.cert.pem"
  ln -sfn "$up/public/permissions_ca.cert.pem" "$dir/permissions_ca.cert.pem"
  [[ -z $rel ]] || ln -sfn "$(realpath --relative-to="$dir" "$keystore/enclaves")/governance.p7s" "$dir/governance.p7s"
  if ! [[ -f $dir/cert.pem && -f $dir/key.pem ]]; then
    new_key "$dir/key.pem.tmp"
    openssl req -new -key "$dir/key.pem.tmp" -subj "$(subject_cn "$e")" 2>/dev/null |
      openssl x509 -req -CA "$keystore/public/identity_ca.cert.pem" -CAkey "$keystore/private/identity_ca.key.pem" \
        -set_serial "$(serial)" -days 3650 -sha256 -extfile <(echo basicConstraints=CA:FALSE) \
        -out "$dir/cert.pem.tmp" 2>/dev/null || die "openssl could not make the certificate of $e"
    mv "$dir/key.pem.tmp" "$dir/key.pem"
    mv "$dir/cert.pem.tmp" "$dir/cert.pem"
  fi
  policy=${policy_of[$e]:-default}
  python3 "$here/policy_permissions.py" permissions "$policy" "$e" "$domain" \
    "$(iso_date startdate "$dir/cert.pem")" "$(iso_date enddate "$dir/cert.pem")" >"$dir/permissions.xml.tmp" \
    || die "cannot write the permissions of $e from policy '$policy'"
  mv "$dir/permissions.xml.tmp" "$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s" || die "openssl could not sign $dir/permissions.xml"
  echo "enclave $e: $dir (permissions from ${policy/#default/the default policy: everything allowed})"
done
