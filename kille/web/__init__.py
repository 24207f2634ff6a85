"""``kille web``: a live browser view of the agent (camera, segments, searches, dialogue, state).

:mod:`kille.web.camera` shares the agent's camera with a frame pump, :mod:`kille.web.views`
turns frames, segments and saliency into what the page draws, :mod:`kille.web.state` summarises
the information state and what was learned, :mod:`kille.web.session` runs the agent on one
worker thread, and :mod:`kille.web.app` serves the page and its websocket (Starlette). Needs the
``kille[web]`` extra.
"""
