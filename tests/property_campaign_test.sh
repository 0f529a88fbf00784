#!/usr/bin/env bash
# tests/property_campaign_test.sh BUILD_DIR — proofs/property_campaign.sh passes on real properties and
# reports a failing one (a stand-in binary that fails like RapidCheck does) with its reproduce string.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$1
out=$(WSAN_BUILD_DIR=$build "$root/proofs/property_campaign.sh" --seeds 2 --cases 25 --first-seed 11 --filter 'Lemma41.AnyAmplitudes*')
echo "$out"
grep -q '^campaign: runs=2 failed=0 properties=1 seeds=11..12 cases_per_run=25$' <<<"$out"
grep -q '^pass Lemma41.AnyAmplitudesAreSafeWhenAllThreeSidesAreWithinRc seed=12$' <<<"$out"
# A property binary whose second seed fails.
fake=$(mktemp -d)
trap 'rm -rf "$fake"' EXIT
mkdir -p "$fake/properties"
cat > "$fake/properties/wsan_properties" <<'FAKE'
#!/usr/bin/env bash
if [[ $1 == --gtest_list_tests ]]; then printf 'Fake.\n  Property\n'; exit 0; fi
if [[ $RC_PARAMS == *seed=6* ]]; then
  echo "Falsifiable after 3 tests"; echo 'Some of your RapidCheck properties had failures. To reproduce, set RC_PARAMS="reproduce=ABCD"'
  echo "[  FAILED  ] 1 test"; exit 1
fi
echo "[  PASSED  ] 1 test."
FAKE
chmod +x "$fake/properties/wsan_properties"
set +e
out=$(WSAN_BUILD_DIR=$fake "$root/proofs/property_campaign.sh" --seeds 3 --cases 5 --first-seed 5 --jobs 1)
rc=$?
set -e
echo "$out"
[[ $rc == 1 ]] || { echo "a failing run must make the campaign exit 1, got $rc"; exit 1; }
grep -q '^FAIL Fake.Property seed=6$' <<<"$out"
grep -q 'reproduce=ABCD' <<<"$out"
grep -q '^campaign: runs=3 failed=1 ' <<<"$out"
echo "property_campaign_test: ok"
