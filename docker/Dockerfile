# viewpoint-server in two stages on Debian bookworm. The build stage installs exactly what CI installs
# (.ci/install-deps reads .ci/packages.txt); the runtime stage keeps only the shared libraries the
# server loads, the web client and the sample data.
#   docker build -f docker/Dockerfile -t viewpoint .
#   docker compose -f docker/compose.yaml up
FROM debian:bookworm AS build
WORKDIR /src
COPY .ci/ .ci/
RUN .ci/install-deps && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cd client/web && npm ci --no-audit --no-fund --loglevel=error
RUN cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DVP_TESTS=OFF -DVP_BENCH=OFF \
 && cmake --build /build --target viewpoint-server viewpoint viewpoint-samples

FROM debian:bookworm-slim AS runtime
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libembree3-3 libtbb12 libassimp5 libsqlite3-0 libpng16-16 liblz4-1 libspdlog1.10 libfmt9 \
      libpqxx-6.4 libpq5 \
      curl ca-certificates \
 && rm -rf /var/lib/apt/lists/*
COPY --from=build /build/bin/viewpoint-server /build/bin/viewpoint /build/bin/viewpoint-samples /usr/local/bin/
COPY --from=build /src/client/web /opt/viewpoint/web
RUN useradd --system --home /var/lib/viewpoint viewpoint && mkdir -p /var/lib/viewpoint \
 && chown viewpoint /var/lib/viewpoint
USER viewpoint
ENV VIEWPOINT_LISTEN=0.0.0.0:8080 \
    VIEWPOINT_DB=/var/lib/viewpoint/viewpoint.db \
    VIEWPOINT_WEB_ROOT=/opt/viewpoint/web
VOLUME /var/lib/viewpoint
EXPOSE 8080
HEALTHCHECK --interval=30s --timeout=5s CMD curl -fsS http://127.0.0.1:8080/healthz || exit 1
ENTRYPOINT ["viewpoint-server"]
