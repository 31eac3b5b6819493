# ars-dist image: the package installed exactly as the README does, on a slim Python, as a non-root user.
# Build from the repository root:   docker build -f docker/Dockerfile -t ars-dist:0.1.0 .
# Run (Ray keeps its object store in /dev/shm; give it room):
#   docker run --rm --shm-size=2g ars-dist:0.1.0 ars-dist train configs/quickstart.yaml --out /home/ars/runs/quickstart
FROM python:3.11-slim-bookworm

# Runtime libraries the eclipse-sumo wheel's binaries (sumo, netconvert, sumo-gui) and libsumo link
# against (checked with ldd). Not pinned: Debian's point releases replace them in place.
# hadolint ignore=DL3008
RUN apt-get update \
    && apt-get install -y --no-install-recommends libx11-6 libxext6 libxrender1 libgl1 libexpat1 libatomic1 \
    && rm -rf /var/lib/apt/lists/*

RUN useradd --create-home --uid 1000 ars
WORKDIR /opt/ars-dist
COPY pyproject.toml README.md ./
COPY ars_dist ./ars_dist
COPY workers ./workers
COPY configs ./configs
COPY cluster ./cluster
# The README's install step, as written there.
RUN pip install --no-cache-dir -e . && chown -R 1000:1000 /opt/ars-dist

USER 1000:1000
ENV ARS_DIST_HOME=/opt/ars-dist \
    ARS_DIST_CACHE=/home/ars/.cache/ars-dist/scenarios
# Ray's ports (6379 GCS, 8265 dashboard, 10001 client) are deliberately not EXPOSEd: reach them over
# SSH port-forwarding only (docs/cluster.md, "Security defaults").
CMD ["ars-dist", "--help"]
