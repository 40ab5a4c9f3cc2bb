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
volumes:
  viewpoint-data:
