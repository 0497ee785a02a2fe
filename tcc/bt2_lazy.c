/* bt2_lazy.c - the libbabeltrace2 functions rtframe calls, as trampolines
 * (bt2_lazy.h).
 *
 * One list (RTF_BT2_FUNCS) names each function with its prototype from
 * <babeltrace2/babeltrace.h>, the arguments it forwards and the value it returns
 * when libbabeltrace2 cannot be used: NULL for a pointer, the ERROR (else
 * MEMORY_ERROR) value of a status enum, NOT_AVAILABLE for a property, 0 for a
 * count or a value (only reachable with an object the library made, so never
 * without it); a void one does nothing. Each entry becomes a hidden definition of
 * that function (RTF__LAZYLIB_FN, rtf_lazylib.h) that resolves the real one on its
 * first call: dlopen of RTF_BABELTRACE2_SONAME once per process, dlsym cached. A
 * function trace_reader.c starts to call goes into the list (the link fails until
 * it does).
 */
#include <babeltrace2/babeltrace.h>
#include <string.h>

#include "bt2_lazy.h"
#include "rtf_build.h"
#include "rtf_lazylib.h"

static struct rtf__lazylib g_bt = RTF__LAZYLIB_INIT(RTF_BABELTRACE2_SONAME);

/* X(return type, name, (parameters), (arguments), failure value); V(name,
 * (parameters), (arguments)) for the void ones. */
#define RTF_BT2_FUNCS(X, V)                                                             \
	X(const bt_port_input *, bt_component_filter_borrow_input_port_by_index_const,  \
	  (const bt_component_filter *component, uint64_t index), (component, index),   \
	  NULL)                                                                         \
	X(const bt_port_output *,                                                       \
	  bt_component_filter_borrow_output_port_by_name_const,                         \
	  (const bt_component_filter *component, const char *name), (component, name),  \
	  NULL)                                                                         \
	X(uint64_t, bt_component_filter_get_input_port_count,                           \
	  (const bt_component_filter *component), (component), 0)                       \
	X(const bt_port_input *, bt_component_sink_borrow_input_port_by_name_const,     \
	  (const bt_component_sink *component, const char *name), (component, name),    \
	  NULL)                                                                         \
	X(const bt_port_output *,                                                       \
	  bt_component_source_borrow_output_port_by_index_const,                        \
	  (const bt_component_source *component, uint64_t index), (component, index),   \
	  NULL)                                                                         \
	X(uint64_t, bt_component_source_get_output_port_count,                          \
	  (const bt_component_source *component), (component), 0)                       \
	V(bt_current_thread_clear_error, (void), ())                                    \
	X(const bt_error *, bt_current_thread_take_error, (void), (), NULL)             \
	X(const bt_error_cause *, bt_error_borrow_cause_by_index,                       \
	  (const bt_error *error, uint64_t index), (error, index), NULL)                \
	X(const char *, bt_error_cause_get_message,                                     \
	  (const bt_error_cause *error_cause), (error_cause), NULL)                     \
	X(uint64_t, bt_error_get_cause_count, (const bt_error *error), (error), 0)      \
	V(bt_error_release, (const bt_error *error), (error))                           \
	X(const bt_event_class *, bt_event_borrow_class_const,                          \
	  (const bt_event *event), (event), NULL)                                       \
	X(const bt_field *, bt_event_borrow_common_context_field_const,                 \
	  (const bt_event *event), (event), NULL)                                       \
	X(const bt_field *, bt_event_borrow_payload_field_const,                        \
	  (const bt_event *event), (event), NULL)                                       \
	X(const bt_stream *, bt_event_borrow_stream_const, (const bt_event *event),     \
	  (event), NULL)                                                                \
	X(const bt_field_class *, bt_event_class_borrow_payload_field_class_const,      \
	  (const bt_event_class *event_class), (event_class), NULL)                     \
	X(const char *, bt_event_class_get_name, (const bt_event_class *event_class),   \
	  (event_class), NULL)                                                          \
	X(const bt_field *, bt_field_array_borrow_element_field_by_index_const,         \
	  (const bt_field *field, uint64_t index), (field, index), NULL)                \
	X(uint64_t, bt_field_array_get_length, (const bt_field *field), (field), 0)     \
	X(const bt_field_class *,                                                       \
	  bt_field_class_array_borrow_element_field_class_const,                        \
	  (const bt_field_class *field_class), (field_class), NULL)                     \
	X(bt_field_class_type, bt_field_class_get_type,                                 \
	  (const bt_field_class *field_class), (field_class), (bt_field_class_type)0)   \
	X(const bt_field_class_structure_member *,                                      \
	  bt_field_class_structure_borrow_member_by_index_const,                        \
	  (const bt_field_class *field_class, uint64_t index), (field_class, index),    \
	  NULL)                                                                         \
	X(uint64_t, bt_field_class_structure_get_member_count,                          \
	  (const bt_field_class *field_class), (field_class), 0)                        \
	X(const bt_field_class *,                                                       \
	  bt_field_class_structure_member_borrow_field_class_const,                     \
	  (const bt_field_class_structure_member *member), (member), NULL)              \
	X(const char *, bt_field_class_structure_member_get_name,                       \
	  (const bt_field_class_structure_member *member), (member), NULL)              \
	X(int64_t, bt_field_integer_signed_get_value, (const bt_field *field),          \
	  (field), 0)                                                                   \
	X(uint64_t, bt_field_integer_unsigned_get_value, (const bt_field *field),       \
	  (field), 0)                                                                   \
	X(const char *, bt_field_string_get_value, (const bt_field *field), (field),    \
	  NULL)                                                                         \
	X(const bt_field *, bt_field_structure_borrow_member_field_by_index_const,      \
	  (const bt_field *field, uint64_t index), (field, index), NULL)                \
	X(bt_graph_add_component_status, bt_graph_add_filter_component,                 \
	  (bt_graph *graph, const bt_component_class_filter *component_class,           \
	  const char *name, const bt_value *params, bt_logging_level logging_level,     \
	  const bt_component_filter **component), (graph, component_class, name,        \
	  params, logging_level, component), BT_GRAPH_ADD_COMPONENT_STATUS_ERROR)       \
	X(bt_graph_add_component_status, bt_graph_add_simple_sink_component,            \
	  (bt_graph *graph, const char *name,                                           \
	  bt_graph_simple_sink_component_initialize_func initialize_func,               \
	  bt_graph_simple_sink_component_consume_func consume_func,                     \
	  bt_graph_simple_sink_component_finalize_func finalize_func, void *user_data,  \
	  const bt_component_sink **component), (graph, name, initialize_func,          \
	  consume_func, finalize_func, user_data, component),                           \
	  BT_GRAPH_ADD_COMPONENT_STATUS_ERROR)                                          \
	X(bt_graph_add_component_status, bt_graph_add_source_component,                 \
	  (bt_graph *graph, const bt_component_class_source *component_class,           \
	  const char *name, const bt_value *params, bt_logging_level logging_level,     \
	  const bt_component_source **component), (graph, component_class, name,        \
	  params, logging_level, component), BT_GRAPH_ADD_COMPONENT_STATUS_ERROR)       \
	X(bt_graph_connect_ports_status, bt_graph_connect_ports, (bt_graph *graph,      \
	  const bt_port_output *upstream_port, const bt_port_input *downstream_port,    \
	  const bt_connection **connection), (graph, upstream_port, downstream_port,    \
	  connection), BT_GRAPH_CONNECT_PORTS_STATUS_ERROR)                             \
	X(bt_graph *, bt_graph_create, (uint64_t mip_version), (mip_version), NULL)     \
	V(bt_graph_put_ref, (const bt_graph *graph), (graph))                           \
	X(bt_graph_run_status, bt_graph_run, (bt_graph *graph), (graph),                \
	  BT_GRAPH_RUN_STATUS_ERROR)                                                    \
	X(bt_property_availability, bt_message_discarded_events_get_count,              \
	  (const bt_message *message, uint64_t *count), (message, count),               \
	  BT_PROPERTY_AVAILABILITY_NOT_AVAILABLE)                                       \
	X(bt_property_availability, bt_message_discarded_packets_get_count,             \
	  (const bt_message *message, uint64_t *count), (message, count),               \
	  BT_PROPERTY_AVAILABILITY_NOT_AVAILABLE)                                       \
	X(const bt_event *, bt_message_event_borrow_event_const,                        \
	  (const bt_message *message), (message), NULL)                                 \
	X(bt_message_type, bt_message_get_type, (const bt_message *message),            \
	  (message), (bt_message_type)0)                                                \
	X(bt_message_iterator_next_status, bt_message_iterator_next,                    \
	  (bt_message_iterator *message_iterator, bt_message_array_const *messages,     \
	  uint64_t *count), (message_iterator, messages, count),                        \
	  BT_MESSAGE_ITERATOR_NEXT_STATUS_ERROR)                                        \
	V(bt_message_put_ref, (const bt_message *message), (message))                   \
	X(const bt_component_class_filter *,                                            \
	  bt_plugin_borrow_filter_component_class_by_name_const,                        \
	  (const bt_plugin *plugin, const char *name), (plugin, name), NULL)            \
	X(const bt_component_class_source *,                                            \
	  bt_plugin_borrow_source_component_class_by_name_const,                        \
	  (const bt_plugin *plugin, const char *name), (plugin, name), NULL)            \
	X(bt_plugin_find_status, bt_plugin_find, (const char *plugin_name,              \
	  bt_bool find_in_std_env_var, bt_bool find_in_user_dir,                        \
	  bt_bool find_in_sys_dir, bt_bool find_in_static, bt_bool fail_on_load_error,  \
	  const bt_plugin **plugin), (plugin_name, find_in_std_env_var,                 \
	  find_in_user_dir, find_in_sys_dir, find_in_static, fail_on_load_error,        \
	  plugin), BT_PLUGIN_FIND_STATUS_ERROR)                                         \
	V(bt_plugin_put_ref, (const bt_plugin *plugin), (plugin))                       \
	X(const bt_stream_class *, bt_stream_borrow_class_const,                        \
	  (const bt_stream *stream), (stream), NULL)                                    \
	X(const bt_trace *, bt_stream_borrow_trace_const, (const bt_stream *stream),    \
	  (stream), NULL)                                                               \
	X(const bt_field_class *,                                                       \
	  bt_stream_class_borrow_event_common_context_field_class_const,                \
	  (const bt_stream_class *stream_class), (stream_class), NULL)                  \
	X(const bt_value *, bt_trace_borrow_environment_entry_value_by_name_const,      \
	  (const bt_trace *trace, const char *name), (trace, name), NULL)               \
	X(bt_value_array_append_element_status, bt_value_array_append_string_element,   \
	  (bt_value *value, const char *raw_value), (value, raw_value),                 \
	  BT_VALUE_ARRAY_APPEND_ELEMENT_STATUS_MEMORY_ERROR)                            \
	X(bt_value_type, bt_value_get_type, (const bt_value *value), (value),           \
	  (bt_value_type)0)                                                             \
	X(int64_t, bt_value_integer_signed_get, (const bt_value *value), (value), 0)    \
	X(uint64_t, bt_value_integer_unsigned_get, (const bt_value *value), (value),    \
	  0)                                                                            \
	X(bt_value *, bt_value_map_create, (void), (), NULL)                            \
	X(bt_value_map_insert_entry_status, bt_value_map_insert_empty_array_entry,      \
	  (bt_value *value, const char *key, bt_value **entry_value), (value, key,      \
	  entry_value), BT_VALUE_MAP_INSERT_ENTRY_STATUS_MEMORY_ERROR)                  \
	V(bt_value_put_ref, (const bt_value *value), (value))

#define RTF__LAZYLIB_THIS g_bt
RTF__LAZYLIB_DEFINE_ALL(RTF_BT2_FUNCS)

static void resolve_all(void)
{
	RTF__LAZYLIB_RESOLVE_ALL(RTF_BT2_FUNCS)
}

/* checked before a reading starts */
const char *rtf__bt2_error(void)
{
	return rtf__lazylib_check(&g_bt, resolve_all);
}

int rtf__bt2_lazy_soname_for_test(const char *soname)
{
	return rtf__lazylib_set_soname(&g_bt, soname);
}
