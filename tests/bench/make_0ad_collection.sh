#!/usr/bin/env bash
# make_0ad_collection.sh OUTDIR
#
# Builds a second labelled retrieval collection, of other kinds of shapes than the furniture set
# (shared/data/furniture), for cross-validated retrieval figures: about 220 meshes in 20 classes
# taken from the art of the game 0 A.D. (Debian package 0ad-data, CC-BY-SA-3.0, Wildfire Games).
# Organic shapes (animals, human figures, heads, trees, rocks, mushrooms) and man-made ones
# (houses, ships, siege engines, vehicles, shields, helmets, pottery).
#
# Layout, as in shared/data/furniture and as `viewpoint eval DIR` reads it: one folder per class,
# holding one mesh per model:
#   OUTDIR/<class>/<model>.obj      the model's geometry only (positions and triangles)
#   OUTDIR/labels.tsv               relpath, class, triangles, license, source (header line first)
#   OUTDIR/COPYRIGHT-0ad            where the meshes come from and their license
#
# Needs (it installs nothing itself):
#   0ad-data   the game's data: /usr/share/games/0ad/mods/public/public.zip (1.4 GB download)
#   unzip      to take the meshes out of that archive
#   python3    (standard library only) to read the game's mesh format and write OBJ
# e.g. `apt-get install -y 0ad-data unzip python3`. The Debian package ships the meshes only in the
# game's compiled form, PMD ("*.dae.cached.pmd", no COLLADA sources), which assimp cannot read, so
# a small reader below converts them instead.
#
# The selection is deterministic: the mesh files are listed in sorted order and each class is an
# explicit list of path patterns (shell globs on the path under art/meshes, without the
# .dae.cached.pmd suffix; a leading ! excludes). Within a class, in that order, a mesh is skipped if
#   - it has fewer than 50 triangles (after welding equal positions and dropping degenerate ones),
#   - it is a flat plane (thinnest side of its bounding box under 1% of the longest: decals),
#   - it nearly duplicates a mesh already kept in the class: the game has many re-skinned or
#     slightly edited copies of one model (eight of its nine horses are one). The test: both scaled to
#     their bounding sphere in the game's own frame, the 32^3 voxels their surfaces touch overlap
#     with a Jaccard index of at least 0.7.
# If more than 12 remain, 12 evenly spaced ones (in that order) are kept, so classes stay
# comparable in size; a class with fewer than 6 is an error. Counts per class are printed.
set -euo pipefail

if [[ $# -ne 1 || $1 == -* ]]; then
  echo "usage: $0 OUTDIR   (OUTDIR must be absent or empty)" >&2
  exit 2
fi
OUTDIR=$1
ZIP=/usr/share/games/0ad/mods/public/public.zip
PYTHON=${PYTHON:-python3}

[[ -f $ZIP ]] || { echo "$ZIP not found: install the Debian package 0ad-data" >&2; exit 1; }
command -v unzip >/dev/null || { echo "unzip not found: install the Debian package unzip" >&2; exit 1; }
command -v "$PYTHON" >/dev/null || { echo "$PYTHON not found: install the Debian package python3" >&2; exit 1; }
if [[ -e $OUTDIR && ! -d $OUTDIR ]] || [[ -d $OUTDIR && -n $(ls -A "$OUTDIR") ]]; then
  echo "$OUTDIR must be absent or an empty directory" >&2
  exit 1
fi
mkdir -p "$OUTDIR"

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
unzip -q "$ZIP" 'art/meshes/*.pmd' -d "$WORK"

# class   patterns (see above). Classes are written in this order.
cat >"$WORK/classes" <<'EOF'
# bovids: aurochs, bulls, cows, sanga, zebu, muskox, wildebeest
bovine      skeletal/auroch_* skeletal/bull_* skeletal/cattle_* skeletal/sanga_cattle_* skeletal/zebu skeletal/muskox skeletal/wildebeest_*
# slender hoofed animals: horses, donkey, zebra, deer, goats, sheep, camels, giraffes
ungulate    skeletal/horse* skeletal/pony skeletal/donkey skeletal/zebra skeletal/deer_mesh gaia/temp_deer_* skeletal/goat* skeletal/sheep gaia/temp_sheep2 skeletal/camel* skeletal/giraffe_*
# big cats, bears, wolves, dogs, fox
carnivore   skeletal/animal_lion* skeletal/tiger skeletal/bear* skeletal/wolf* skeletal/mastiff* skeletal/fox
elephant    skeletal/elephant* skeletal/maur_elephant_*
# units' body meshes (headless: heads are props) and statues of people
human       skeletal/campaigns/* skeletal/new/* props/rome_statue_? props/statue_aphrodite_* props/ptol_civic_centre_statue_* props/ptol_temple_statue props/sele_wonder_statue structural/isis_statue structural/ptol_statue_s*_*male structural/ptol_statue_walking_*male structural/gaul_cult_statue
# units' heads with hair and beards
head        props/new/head_* props/new/dude_head props/new/dudette_head_* props/heads/head_kush_0?
conifer     gaia/fir_tree_* gaia/pine[0-9]* gaia/pine_default_* gaia/pine_black_*_live gaia/tree_pine_aleppo_* gaia/cedar_atlas_[123] gaia/cedar_atlas_young_[123] gaia/cypress_mediterranean_wild*
broadleaf   gaia/deciduous_* gaia/euro_birch_* gaia/oak_hungarian_[123] gaia/oak_holly_[1-4] gaia/tree_oak_new_[a-f] gaia/tree_elm_* gaia/maple_? gaia/poplar_* gaia/tree_olive_* gaia/kapok_tree_?
palm        gaia/palm_date_new_[1-6] gaia/palm_palmyra_* gaia/palm_areca_* gaia/tree_cretan_date_palm_0? gaia/tree_palm_tropical_* gaia/palm_medit_fan_new_* gaia/tree_palm_date_[a-e] gaia/palm_doum_*
rock        gaia/stone_granite_* gaia/rock_shoreline_* gaia/wrld_rock_* gaia/geo_medit_* gaia/geo_desert_* gaia/stone_weathered_* gaia/stone_furrowed_*
mushroom    gaia/mushrooms/*
# dwellings of every civilisation (not the ones whose mesh is split in parts)
house       structural/*_house_* !*foundation !*scaffolding !*struct_b !*nature !*ice_house* !structural/hele_house_[bc] !structural/maur_house_*
# hulls (sails, tents and shields are separate props)
ship        structural/*ship* structural/*trireme structural/*bireme structural/*_tri structural/*_qui structural/*_bir structural/*boat* structural/*merch* structural/celt_barge structural/celt_skiff structural/celt_warship structural/celt_rowboat structural/hele_kyrenia structural/viking_longship !*sail* !*tent !*shields !*tower
siege_ram   structural/*_siege_ram structural/*_ram props/brit_workshop_ram
# stone throwers and bolt shooters
artillery   props/siege_artillery/lithobolos* props/siege_artillery/oxybeles* props/siege_artillery/polybolos* props/siege_artillery/rome_ballista* props/siege_artillery/scorpio* structural/hele_lithobolos structural/hele_oxybeles structural/kart_ballista structural/ptol_polybolos structural/rome_ballista structural/siege_onager structural/han_mangonel
chariot     structural/*chariot* props/special/celt_chariot props/brit_workshop_chariot_0?
# carts, wagons, handcarts
cart        props/*cart props/*cart_big props/*cart_large props/special/wagon_* props/wrld_handcart skeletal/trader_cart props/special/catafalque_two_wheel
shield      props/shield/* !props/shield/props/* !props/shield/howdah*
# helmets only (no hats, turbans, crowns, hair, crests)
helmet      props/helmet/cart_* props/helmet/celt_* props/helmet/gladiator_* props/helmet/han_* props/helmet/hele_* props/helmet/iber_* props/helmet/kush_skull_cap* props/helmet/maur_helmet_* props/helmet/pers_conical_* props/helmet/ptol_* props/helmet/rome_* props/helmet/sele_* !*hood !*mistletoe !*bandana !*han_cap !*hairbun !*ricehat !*kausia* !*straw* !*crown_snake* !*romanized_crest
# amphorae, jars, vases
vase        props/amphora_? props/kush_nuba_camp_pottery_* props/wrld_vase_? props/vase
EOF

"$PYTHON" - "$WORK/art/meshes" "$WORK/classes" "$OUTDIR" <<'PY'
import fnmatch, math, os, struct, sys

meshes, table_path, outdir = sys.argv[1:4]
SUFFIX = '.dae.cached.pmd'
MIN_TRIANGLES, FLAT, DUPLICATE, GRID, CAP, MIN_CLASS = 50, 0.01, 0.70, 32, 12, 6


def read_pmd(path):
    """Positions and triangles of a 0 A.D. PMD mesh (version 3+: vertices in bind pose)."""
    data = open(path, 'rb').read()
    magic, version, _ = struct.unpack_from('<4sII', data, 0)
    if magic != b'PSMD' or version < 3:
        raise ValueError('not a PMD file of version 3 or later')
    off = 12
    (nv,) = struct.unpack_from('<I', data, off); off += 4
    uv_sets = 1
    if version >= 4:
        (uv_sets,) = struct.unpack_from('<I', data, off); off += 4
    stride = 12 + 12 + 8 * uv_sets + 4 + 16   # position, normal, uvs, 4 bone ids, 4 weights
    positions = [struct.unpack_from('<3f', data, off + i * stride) for i in range(nv)]
    off += nv * stride
    (nf,) = struct.unpack_from('<I', data, off); off += 4
    faces = [struct.unpack_from('<3H', data, off + 6 * i) for i in range(nf)]
    if any(max(f) >= nv for f in faces):
        raise ValueError('a face index is out of range')
    index, verts, remap = {}, [], []
    for p in positions:                       # weld equal positions (split at UV seams)
        if p not in index:
            index[p] = len(verts)
            verts.append(p)
        remap.append(index[p])
    tris = []
    for f in faces:
        a, b, c = (remap[i] for i in f)
        if a != b and b != c and a != c:
            tris.append((a, b, c))
    used = sorted({i for t in tris for i in t})  # keep referenced vertices only
    renum = {old: new for new, old in enumerate(used)}
    return [verts[i] for i in used], [tuple(renum[i] for i in t) for t in tris]


def surface_voxels(verts, tris):
    """The GRID^3 voxels of the bounding sphere's cube that the surface touches."""
    lo = [min(v[k] for v in verts) for k in range(3)]
    hi = [max(v[k] for v in verts) for k in range(3)]
    c = [(lo[k] + hi[k]) / 2 for k in range(3)]
    r = max(math.dist(v, c) for v in verts) or 1.0
    p = [[(v[k] - c[k]) / r for k in range(3)] for v in verts]
    step, cells = 1.0 / GRID, set()           # samples every half voxel
    for t in tris:
        a, b, d = p[t[0]], p[t[1]], p[t[2]]
        n = max(1, math.ceil(max(math.dist(a, b), math.dist(b, d), math.dist(a, d)) / step))
        for i in range(n + 1):
            for j in range(n + 1 - i):
                u, w = i / n, j / n
                cells.add(tuple(min(GRID - 1, int((a[k] * (1 - u - w) + b[k] * u + d[k] * w + 1) / 2 * GRID))
                                for k in range(3)))
    return cells


table = []
for line in open(table_path):
    words = line.split('#')[0].split()
    if words:
        table.append((words[0], words[1:]))
names = sorted(os.path.relpath(os.path.join(root, f), meshes)[:-len(SUFFIX)]
               for root, _, files in os.walk(meshes) for f in files if f.endswith(SUFFIX))

claimed, labels, problems = {}, [], []
print('%-11s %5s  %s' % ('class', 'kept', 'candidates: skipped as unreadable / < 50 triangles / flat / near-duplicate, over the cap'))
for cls, patterns in table:
    include = [q for q in patterns if not q.startswith('!')]
    exclude = [q[1:] for q in patterns if q.startswith('!')]
    candidates = [n for n in names if any(fnmatch.fnmatchcase(n, q) for q in include)
                  and not any(fnmatch.fnmatchcase(n, q) for q in exclude)]
    kept, kept_cells = [], []
    skipped = {'bad': 0, 'few': 0, 'flat': 0, 'dup': 0}
    for n in candidates:
        if n in claimed:
            sys.exit('%s matches both %s and %s' % (n, claimed[n], cls))
        claimed[n] = cls
        try:
            verts, tris = read_pmd(os.path.join(meshes, n + SUFFIX))
        except (ValueError, struct.error):
            skipped['bad'] += 1
            continue
        if len(tris) < MIN_TRIANGLES:
            skipped['few'] += 1
            continue
        ext = sorted(max(v[k] for v in verts) - min(v[k] for v in verts) for k in range(3))
        if ext[0] < FLAT * ext[2]:
            skipped['flat'] += 1
            continue
        cells = surface_voxels(verts, tris)
        if any(len(cells & o) / len(cells | o) >= DUPLICATE for o in kept_cells):
            skipped['dup'] += 1
            continue
        kept.append((n, verts, tris))
        kept_cells.append(cells)
    over = max(0, len(kept) - CAP)
    if over:
        kept = [kept[i * len(kept) // CAP] for i in range(CAP)]
    print('%-11s %5d  %d: %d / %d / %d / %d, %d' % (cls, len(kept), len(candidates), skipped['bad'],
                                                    skipped['few'], skipped['flat'], skipped['dup'], over))
    if len(kept) < MIN_CLASS:
        problems.append('%s has %d models (fewer than %d)' % (cls, len(kept), MIN_CLASS))
    os.makedirs(os.path.join(outdir, cls), exist_ok=True)
    seen = set()
    for n, verts, tris in kept:
        model = os.path.basename(n)
        if model in seen:
            sys.exit('two models named %s in %s' % (model, cls))
        seen.add(model)
        rel = '%s/%s.obj' % (cls, model)
        with open(os.path.join(outdir, rel), 'w') as out:
            out.write('# 0 A.D. art/meshes/%s%s (Wildfire Games, CC-BY-SA-3.0)\n' % (n, SUFFIX))
            out.writelines('v %.6g %.6g %.6g\n' % v for v in verts)
            out.writelines('f %d %d %d\n' % (a + 1, b + 1, c + 1) for a, b, c in tris)
        labels.append((rel, cls, len(tris), 'CC-BY-SA-3.0', 'art/meshes/' + n + SUFFIX))
with open(os.path.join(outdir, 'labels.tsv'), 'w') as out:
    out.write('relpath\tclass\ttriangles\tlicense\tsource\n')
    out.writelines('%s\t%s\t%d\t%s\t%s\n' % row for row in labels)
print('total %d models in %d classes' % (len(labels), len(table)))
if problems:
    sys.exit('\n'.join(problems))
PY

version=$(dpkg-query -W -f '${Version}' 0ad-data 2>/dev/null || echo unknown)
cat >"$OUTDIR/COPYRIGHT-0ad" <<EOF
Meshes converted from the art of 0 A.D. (Debian package 0ad-data, version $version:
$ZIP, art/meshes/), positions and triangles only; labels.tsv names each one's source file.

Copyright: 2010 Wildfire Games <https://play0ad.com>
License: CC-BY-SA-3.0 (https://creativecommons.org/licenses/by-sa/3.0/)
EOF
echo "wrote $OUTDIR"
