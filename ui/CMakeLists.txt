# The desktop layer: ui/session (Qt Core: threads, run data, documents) and ui/views (Widgets;
# Qt Charts only inside ui/views/charts). docs/architecture.md: who owns what on which thread.
add_subdirectory(session)
add_subdirectory(views)
