# docker compose -f docker/compose.yaml up --build
# The database lives in the named volume, so models survive container restarts and upgrades.
services:
  viewpoint:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    ports:
      - "127.0.0.1:8080:8080"
    environment:
      VIEWPOINT_API_KEY: ${VIEWPOINT_API_KEY:-}
    volumes:
      - viewpoint-data:/var/lib/viewpoint
    restart: unless-stopped
    stop_signal: SIGTERM
    stop_grace_period: 30s

# Several nodes on one PostgreSQL (profile multi-node): two API nodes behind nginx on
# 127.0.0.1:8090 and ingestion workers, as many as --scale worker=N asks. Only nginx is published;
# PostgreSQL trusts the compose network alone.
#   docker compose -f docker/compose.yaml --profile multi-node up --build --scale worker=2 \
#     postgres api-a api-b worker nginx
  postgres:
    profiles: [multi-node]
    image: postgres:15-bookworm
    environment:
      POSTGRES_USER: viewpoint
      POSTGRES_DB: viewpoint
      POSTGRES_HOST_AUTH_METHOD: trust
    volumes:
      - viewpoint-postgres:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "viewpoint"]
      interval: 2s
      retries: 30
    restart: unless-stopped
  api-a: &api
    profiles: [multi-node]
    build:
      context: ..
      dockerfile: docker/Dockerfile
    command: ["--role", "api"]
    environment: &node-environment
      VIEWPOINT_DB: postgresql://viewpoint@postgres:5432/viewpoint
      VIEWPOINT_API_KEY: ${VIEWPOINT_API_KEY:-}
    depends_on:
      postgres:
        condition: service_healthy
    restart: unless-stopped
    stop_signal: SIGTERM
    stop_grace_period: 30s
  api-b: *api
  worker:
    <<: *api
    command: ["--role", "worker", "--lease-seconds", "30"]
    environment: *node-environment
  nginx:
    profiles: [multi-node]
    image: nginx:stable-bookworm
    ports:
      - "127.0.0.1:8090:8090"
    volumes:
      - ./nginx.conf:/etc/nginx/conf.d/default.conf:ro
    depends_on: [api-a, api-b]
    restart: unless-stopped
volumes:
  viewpoint-data:
  viewpoint-postgres:
