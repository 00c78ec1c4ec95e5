# Layer io: text, file and number-formatting utilities: no numerics, no model.
# May include: io (cmake/CheckLayers.cmake); links the layers it uses.
platebif_add_layer(platebif_io
  SOURCES
    atomic_file.cc
    edit_distance.cc
    heap_tuning.cc
    ini_text.cc
    json_reader.cc
    json_writer.cc
    message_text.cc
    number_text.cc
    text_file.cc
    atomic_file.h
    edit_distance.h
    heap_tuning.h
    ini_text.h
    json_reader.h
    json_writer.h
    message_text.h
    number_text.h
    report_format.h
    text_file.h
    usage_error.h
    value_rule.h
  PRIVATE_DEPS
    nlohmann_json::nlohmann_json
)
