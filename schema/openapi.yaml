openapi: 3.0.3
info:
  title: Viewpoint retrieval server
  version: 0.1.0
  license:
    name: MIT
    url: https://opensource.org/licenses/MIT
  description: >-
    Shape retrieval by the viewpoint channel. Uploads are analyzed by a worker pool; stored models are
    compared by spherical registration over all of SO(3) of named spheres of their viewpoint channel
    (by default VKL, projected area, VE and unstability, each on its own rotation; VMI and saliency
    reported), with an in-memory index and a prefilter over rotation-invariant features. Errors are {"error":{"code","message"}}. With an API key configured,
    writes (upload, change, delete) need "Authorization: Bearer KEY" (reads too with --protect-reads, which
    is why reads declare the key as optional); the scheme is case-insensitive, a repeated
    Authorization header is a 400. The key and an announced Content-Length are checked on the
    headers, before the body is read (no "100 Continue" to a request that will be refused).
    Expensive requests (uploads, /api/query, reports, geometry, exhaustive similarity) run on their
    own bounded pool: beyond --max-heavy-requests they are answered 503 with Retry-After at once.
    Ambiguous framing (a Transfer-Encoding other than chunked, Transfer-Encoding with
    Content-Length, obs-fold, a missing or repeated Host) is a 400 that closes the connection. The
    web client is served at "/" (files of client/web; /vendor/three/... from node_modules/three).
servers:
  - url: http://127.0.0.1:8080
components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
  parameters:
    ModelId:
      name: id
      in: path
      required: true
      description: 16 lowercase hex digits (the start of the SHA-1 of the uploaded file)
      schema:
        type: string
        pattern: "^[0-9a-f]{16}$"
    K:
      name: k
      in: query
      required: false
      description: number of results
      schema:
        type: integer
        minimum: 1
        maximum: 1000
        default: 10
    Exhaustive:
      name: exhaustive
      in: query
      required: false
      description: register against every stored model instead of the prefilter's candidates
      schema:
        type: boolean
        default: false
    Up:
      name: up
      in: query
      required: false
      description: >-
        the axis that points up in the model's pictures (thumbnail, best-view pictures, the web viewer);
        default the server's --up-axis, else the format's convention (STL +Z; glTF, GLB, OBJ, PLY, OFF +Y).
        Send "+" as %2B; a "+" decoded as a space is read as "+". Descriptors do not depend on it.
      schema:
        $ref: "#/components/schemas/UpAxis"
  responses:
    Error:
      description: an error
      content:
        application/json:
          schema:
            $ref: "#/components/schemas/Error"
  schemas:
    UpAxis:
      type: string
      enum: ["+X", "-X", "+Y", "-Y", "+Z", "-Z"]
    Rotation:
      type: array
      description: >-
        row-major 3x3 matrix R that turns the match onto the query: the match's sphere rotated by R has
        the value g(R^T x) at direction x, and R applied to the match's normalized mesh aligns it with
        the query's (the rotation of the heaviest weighted sphere; each sphere has its own)
      minItems: 9
      maxItems: 9
      items:
        type: number
    Error:
      type: object
      required: [error]
      properties:
        error:
          type: object
          required: [code, message]
          properties:
            code:
              type: string
              description: bad_input, invalid_argument, bad_request (400); unauthorized (401); not_found (404); method_not_allowed (405); conflict (409); too_large (413); unsupported_format (415); headers_too_large (431); unavailable (503, with Retry-After); internal (500)
            message:
              type: string
    Accepted:
      type: object
      required: [id, job]
      properties:
        id:
          type: string
        job:
          type: integer
          nullable: true
        existing:
          type: boolean
          description: true when the same content was already stored or is being ingested
    Job:
      type: object
      required: [id, state, progress, error]
      properties:
        id:
          type: integer
        model:
          type: string
        name:
          type: string
        kind:
          type: string
          enum: [ingest, reanalyze, thumbnail]
          description: >-
            ingest an upload; reanalyze a stored model whose descriptor record predates the current
            schema (from its stored file, at start-up); draw a thumbnail again
        state:
          type: string
          enum: [pending, running, done, failed]
        progress:
          type: number
          minimum: 0
          maximum: 1
        error:
          type: string
          nullable: true
    Model:
      type: object
      required: [id, name, format, mesh, channel, settings]
      properties:
        id:
          type: string
        name:
          type: string
        format:
          type: string
          enum: [obj, off, ply, stl, gltf, glb]
        up:
          $ref: "#/components/schemas/UpAxis"
        created_at:
          type: string
        file_size:
          type: integer
        content_hash:
          type: string
        mesh:
          type: object
          properties:
            triangles:
              type: integer
            vertices:
              type: integer
            area:
              type: number
            input_triangles:
              type: integer
            degenerate_dropped:
              type: integer
        bounding_sphere:
          type: object
          properties:
            center:
              type: array
              items:
                type: number
            radius:
              type: number
        settings:
          type: object
          properties:
            viewpoints:
              type: integer
            width:
              type: integer
            height:
              type: integer
        channel:
          type: object
          properties:
            H_O:
              type: number
            H_O_given_V:
              type: number
            I_VO:
              type: number
        links:
          type: object
          additionalProperties:
            type: string
    Match:
      type: object
      required: [id, name, d, d_vmi, d_saliency]
      properties:
        id:
          type: string
        name:
          type: string
        d:
          type: number
          description: >-
            combined dissimilarity of the server's weighted spheres (7.3 generalized), registered over
            all of SO(3); D(a, b) = D(b, a)
        d_vmi:
          type: number
          description: >-
            L2 distance of the VMI spheres (7.1), at their own rotation when weighted, else at the
            rotation reported
        d_saliency:
          type: number
          description: L2 distance of the saliency spheres (7.2), the same way
        rotation:
          $ref: "#/components/schemas/Rotation"
    Matches:
      type: array
      items:
        $ref: "#/components/schemas/Match"
    VertexValues:
      type: object
      properties:
        id:
          type: string
        kind:
          type: string
          enum: [saliency, ao]
        vertices:
          type: integer
        values:
          type: array
          items:
            type: number
        pmi:
          type: array
          description: only in the ao answer, for models stored with it; polygonal mutual information I(o,V) (5.2) at the vertices
          items:
            type: number
paths:
  /healthz:
    get:
      operationId: health
      security: []
      summary: liveness (the database answers, on its own connection, and has met no corrupt page or I/O error)
      responses:
        "200":
          description: ok
          content:
            application/json:
              schema:
                type: object
                properties:
                  status:
                    type: string
                  models:
                    type: integer
                  index_size:
                    type: integer
                  queue:
                    type: integer
                  store_errors:
                    type: integer
                    description: store failures since start, SQLite or PostgreSQL (by kind in /metrics; a lost PostgreSQL connection counts as io)
                  integrity_check:
                    type: string
                    enum: [running, done]
                    description: running while the background PRAGMA quick_check of a SQLite file over 2 GiB has not finished (what it finds then answers 503); done otherwise (smaller files are checked before the start)
        "400":
          $ref: "#/components/responses/Error"
        "503":
          description: the store is failing (a corrupt page, an I/O error, the probe query fails, or PostgreSQL cannot be reached); the reason is in the message, with Retry-After
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /metrics:
    get:
      operationId: metrics
      security: []
      summary: Prometheus text (requests by route and status, latency histogram, jobs by state, ingestion time by stage, store errors by kind, models, index size)
      responses:
        "200":
          description: metrics
          content:
            text/plain:
              schema:
                type: string
        "400":
          $ref: "#/components/responses/Error"
  /api/models:
    post:
      operationId: upload_model
      security:
        - bearer: []
      summary: upload a mesh (raw body or multipart/form-data); analysis runs on the worker pool
      parameters:
        - name: name
          in: query
          required: false
          schema:
            type: string
            maxLength: 200
        - name: format
          in: query
          required: false
          description: obj, off, ply, stl, gltf or glb (else from the name's extension, else sniffed)
          schema:
            type: string
        - $ref: "#/components/parameters/Up"
      requestBody:
        required: true
        content:
          application/octet-stream:
            schema:
              type: string
              format: binary
          multipart/form-data:
            schema:
              type: object
              properties:
                file:
                  type: string
                  format: binary
      responses:
        "202":
          description: accepted; poll the job
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Accepted"
        "200":
          description: the same content is already stored
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Accepted"
        "400":
          $ref: "#/components/responses/Error"
        "401":
          $ref: "#/components/responses/Error"
        "413":
          $ref: "#/components/responses/Error"
        "415":
          $ref: "#/components/responses/Error"
        "503":
          $ref: "#/components/responses/Error"
    get:
      operationId: list_models
      security:
        - {}
        - bearer: []
      summary: the stored models, oldest first; all of them, or a page at a time with limit
      description: >-
        Without limit, every stored model. With limit, at most that many, and while more follow,
        a Link header whose rel="next" target is the next page (after the last model of this one,
        so a model added or deleted meanwhile never shifts a page). The order is the time of
        storage, then the id.
      parameters:
        - name: limit
          in: query
          required: false
          description: models per page (absent, every model)
          schema:
            type: integer
            minimum: 1
            maximum: 10000
        - name: after
          in: query
          required: false
          description: the cursor of the page before, as the Link header gives it
          schema:
            type: string
            maxLength: 129
        - name: name
          in: query
          required: false
          description: only models whose name contains this text (ASCII letters in any case)
          schema:
            type: string
            maxLength: 200
      responses:
        "200":
          description: models, oldest first
          headers:
            Link:
              description: '<...>; rel="next": the next page, while one follows (with limit only)'
              schema:
                type: string
          content:
            application/json:
              schema:
                type: array
                items:
                  $ref: "#/components/schemas/Model"
        "400":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/models/{id}:
    parameters:
      - $ref: "#/components/parameters/ModelId"
    get:
      operationId: get_model
      security:
        - {}
        - bearer: []
      summary: one model
      responses:
        "200":
          description: the model
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Model"
        "404":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
    patch:
      operationId: update_model
      summary: change a model's up axis (its thumbnail is drawn again in the worker pool) or its name
      description: >-
        Only pictures change with the axis: descriptors, distances and rankings stay as they were. The
        answer is the model as stored now, with "thumbnail_job", the job that draws the thumbnail again
        (poll /api/jobs/{id}), or null when the axis did not change.
      security:
        - bearer: []
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              properties:
                up:
                  $ref: "#/components/schemas/UpAxis"
                name:
                  type: string
                  minLength: 1
                  maxLength: 200
      responses:
        "200":
          description: the model, changed
          content:
            application/json:
              schema:
                allOf:
                  - $ref: "#/components/schemas/Model"
                  - type: object
                    properties:
                      thumbnail_job:
                        type: integer
                        nullable: true
        "400":
          $ref: "#/components/responses/Error"
        "401":
          $ref: "#/components/responses/Error"
        "404":
          $ref: "#/components/responses/Error"
    delete:
      operationId: delete_model
      security:
        - bearer: []
      summary: delete a model and all its rows
      responses:
        "200":
          description: deleted
          content:
            application/json:
              schema:
                type: object
                properties:
                  id:
                    type: string
                  deleted:
                    type: boolean
        "401":
          $ref: "#/components/responses/Error"
        "404":
          $ref: "#/components/responses/Error"
  /api/models/{id}/descriptor:
    parameters:
      - $ref: "#/components/parameters/ModelId"
    get:
      operationId: get_descriptor
      security:
        - {}
        - bearer: []
      summary: every sphere of the descriptor (one value per viewpoint), viewpoint positions, prefilter features
      responses:
        "200":
          description: descriptor
          content:
            application/json:
              schema:
                type: object
                properties:
                  id:
                    type: string
                  viewpoints:
                    type: integer
                  positions:
                    type: array
                    items:
                      type: array
                      items:
                        type: number
                  vmi:
                    type: array
                    items:
                      type: number
                  saliency:
                    type: array
                    items:
                      type: number
                  spheres:
                    type: object
                    description: >-
                      every sphere of the stored descriptor record by name (vmi, saliency, area, ve, hm,
                      vkl, unstability), one value per viewpoint
                    additionalProperties:
                      type: array
                      items:
                        type: number
                  features:
                    type: array
                    description: >-
                      the prefilter's rotation-invariant features, one equal block per weighted
                      sphere; their Euclidean distance bounds D from below, and with each sphere
                      on its own rotation (the default) so does the sum of the blocks' Euclidean
                      distances, the tighter bound the prefilter ranks by
                    items:
                      type: number
                  unstability:
                    type: array
                    description: >-
                      viewpoint unstability U(v) (3.10), one per viewpoint, on ~500 equal-area patches
                      per squared neighbour angle (README, Definitions)
                    items:
                      type: number
        "404":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/models/{id}/views:
    parameters:
      - $ref: "#/components/parameters/ModelId"
    get:
      operationId: get_views
      security:
        - {}
        - bearer: []
      summary: best views (greedy VMI merging, thesis 4.1)
      responses:
        "200":
          description: views in selection order
          content:
            application/json:
              schema:
                type: object
                properties:
                  id:
                    type: string
                  I_VO:
                    type: number
                  views:
                    type: array
                    items:
                      type: object
                      properties:
                        viewpoint:
                          type: integer
                        position:
                          type: array
                          items:
                            type: number
                        vmi_merged:
                          type: number
                        ratio:
                          type: number
                  picture_view:
                    type: integer
                    description: >-
                      the viewpoint the model's pictures are taken from and the web viewer opens on: the first
                      best view that does not look from well below the model (by its up axis), else the first
                  tours:
                    type: object
                    description: guided (4.2.1) and exploratory (4.2.2) tours as viewpoint ids; absent for models stored without them
                    properties:
                      guided:
                        type: array
                        items:
                          type: integer
                      exploratory:
                        type: array
                        items:
                          type: integer
        "404":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/models/{id}/thumbnail.png:
    parameters:
      - $ref: "#/components/parameters/ModelId"
    get:
      operationId: get_thumbnail
      security:
        - {}
        - bearer: []
      summary: picture of the model from its picture_view, standing on its up axis
      description: >-
        Sent with "Cache-Control: no-cache" and an ETag: a change of up axis draws it again under the same
        URL; If-None-Match with the ETag answers 304.
      responses:
        "304":
          description: not changed since the ETag given in If-None-Match
        "200":
          description: PNG
          content:
            image/png:
              schema:
                type: string
                format: binary
        "404":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/models/{id}/saliency:
    parameters:
      - $ref: "#/components/parameters/ModelId"
    get:
      operationId: get_saliency
      security:
        - {}
        - bearer: []
      summary: mesh saliency (5.6) at the vertices of the normalized mesh
      responses:
        "200":
          description: values
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/VertexValues"
        "404":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/models/{id}/ao:
    parameters:
      - $ref: "#/components/parameters/ModelId"
    get:
      operationId: get_ao
      security:
        - {}
        - bearer: []
      summary: information-theoretic ambient occlusion (6.1) at the vertices
      responses:
        "200":
          description: values
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/VertexValues"
        "404":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/models/{id}/mesh:
    parameters:
      - $ref: "#/components/parameters/ModelId"
    get:
      operationId: get_mesh
      security:
        - {}
        - bearer: []
      summary: the original uploaded file
      responses:
        "200":
          description: the file as uploaded
          content:
            application/octet-stream:
              schema:
                type: string
                format: binary
        "404":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/models/{id}/geometry:
    parameters:
      - $ref: "#/components/parameters/ModelId"
    get:
      operationId: get_geometry
      security:
        - {}
        - bearer: []
      summary: the mesh the server analysed, as binary little-endian PLY
      description: >
        Vertices (float x, y, z in the file's own coordinates) and triangles (uchar count, int
        indices) in the order and numbering of the server's loader: welded vertices, degenerate
        triangles dropped. Per-vertex values (/saliency, /ao) index these vertices.
      responses:
        "200":
          description: a PLY file
          content:
            application/octet-stream:
              schema:
                type: string
                format: binary
        "404":
          $ref: "#/components/responses/Error"
        "503":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/models/{id}/similar:
    parameters:
      - $ref: "#/components/parameters/ModelId"
      - $ref: "#/components/parameters/K"
      - $ref: "#/components/parameters/Exhaustive"
    get:
      operationId: similar_models
      security:
        - {}
        - bearer: []
      summary: the most similar stored models (the model itself first, at d = 0)
      responses:
        "200":
          description: ranked by d
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Matches"
        "400":
          $ref: "#/components/responses/Error"
        "404":
          $ref: "#/components/responses/Error"
        "503":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/models/{id}/compare/{other}:
    parameters:
      - $ref: "#/components/parameters/ModelId"
      - name: other
        in: path
        required: true
        description: the match, 16 lowercase hex digits
        schema:
          type: string
          pattern: "^[0-9a-f]{16}$"
    get:
      operationId: compare_models
      security:
        - {}
        - bearer: []
      summary: why two models are (dis)similar - the registration of the match {other} onto the query {id}
      description: >-
        The distances and rotation of /similar for this pair, the viewpoint directions, and for each
        weighted sphere and VMI and saliency (vmi, saliency, area, ve, hm, vkl, unstability) the query's
        values, the match's values turned by that sphere's rotation onto the query's viewpoints
        (match_aligned[i] = the match's value at R^T v_i, by barycentric interpolation) and their
        difference, all on the scale registration compares them (the server's normalization), with the
        sphere's registered distance d and its weight in D. The L2 norm of a difference approximates d
        (registration compares the spheres' harmonic expansions).
      responses:
        "200":
          description: the comparison
          content:
            application/json:
              schema:
                type: object
                required: [d, d_vmi, d_saliency, rotation, viewpoints, spheres]
                properties:
                  query:
                    type: object
                    properties:
                      id:
                        type: string
                      name:
                        type: string
                      up:
                        $ref: "#/components/schemas/UpAxis"
                  match:
                    type: object
                    properties:
                      id:
                        type: string
                      name:
                        type: string
                      up:
                        $ref: "#/components/schemas/UpAxis"
                  d:
                    type: number
                  d_vmi:
                    type: number
                  d_saliency:
                    type: number
                  rotation:
                    $ref: "#/components/schemas/Rotation"
                  viewpoints:
                    type: array
                    items:
                      type: array
                      items:
                        type: number
                  spheres:
                    type: object
                    additionalProperties:
                      type: object
                      properties:
                        query:
                          type: array
                          items:
                            type: number
                        match_aligned:
                          type: array
                          items:
                            type: number
                        difference:
                          type: array
                          items:
                            type: number
                        d:
                          type: number
                          description: the sphere's registered distance
                        weight:
                          type: number
                          description: its weight in the combined D (0 for a sphere only reported)
        "404":
          $ref: "#/components/responses/Error"
        "409":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/jobs:
    get:
      operationId: list_jobs
      security:
        - {}
        - bearer: []
      summary: the most recent jobs, newest first (ingestions, reanalyses after an upgrade, thumbnails)
      parameters:
        - name: limit
          in: query
          schema:
            type: integer
            minimum: 1
            maximum: 10000
            default: 100
      responses:
        "200":
          description: the jobs
          content:
            application/json:
              schema:
                type: array
                items:
                  $ref: "#/components/schemas/Job"
        "400":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/jobs/{id}:
    parameters:
      - name: id
        in: path
        required: true
        schema:
          type: integer
    get:
      operationId: get_job
      security:
        - {}
        - bearer: []
      summary: state of an ingestion job
      responses:
        "200":
          description: the job
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Job"
        "404":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/query:
    parameters:
      - $ref: "#/components/parameters/K"
      - $ref: "#/components/parameters/Exhaustive"
    post:
      operationId: query_by_mesh
      security:
        - {}
        - bearer: []
      summary: the stored models most similar to an uploaded mesh (nothing is stored)
      requestBody:
        required: true
        content:
          application/octet-stream:
            schema:
              type: string
              format: binary
      responses:
        "200":
          description: ranked by d
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Matches"
        "400":
          $ref: "#/components/responses/Error"
        "413":
          $ref: "#/components/responses/Error"
        "415":
          $ref: "#/components/responses/Error"
        "503":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"
  /api/reports/dissimilarity:
    get:
      operationId: dissimilarity_report
      security:
        - {}
        - bearer: []
      summary: pairwise dissimilarities of stored models (thesis 7.3)
      parameters:
        - name: ids
          in: query
          required: true
          description: comma-separated model ids (at least two), or "all"
          schema:
            type: string
        - name: format
          in: query
          required: false
          schema:
            type: string
            enum: [json, csv, svg, png, html]
            default: json
      responses:
        "200":
          description: the report
          content:
            application/json:
              schema:
                type: object
            text/csv:
              schema:
                type: string
            image/svg+xml:
              schema:
                type: string
            image/png:
              schema:
                type: string
                format: binary
            text/html:
              schema:
                type: string
        "400":
          $ref: "#/components/responses/Error"
        "404":
          $ref: "#/components/responses/Error"
        "409":
          $ref: "#/components/responses/Error"

        "503":
          $ref: "#/components/responses/Error"
        "401":
          description: with --protect-reads, a missing or wrong key
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Error"