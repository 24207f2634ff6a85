<!-- kille test domain: a utility rule fires in the round a probability rule rewrites the variable it reads (x); OpenDial 1.4 values the actions on the value the round began with. -->
<domain>
	<initialstate>
		<variable id="x"><value>old</value></variable>
	</initialstate>
	<model trigger="u_u">
		<rule>
			<case>
				<condition><if var="u_u" relation="contains" value="go"/></condition>
				<effect prob="1"><set var="x" value="new"/></effect>
			</case>
		</rule>
	</model>
	<model trigger="u_u">
		<rule>
			<case>
				<condition><if var="x" value="old"/></condition>
				<effect util="1"><set var="a_m" value="SawOld"/></effect>
			</case>
			<case>
				<condition><if var="x" value="new"/></condition>
				<effect util="1"><set var="a_m" value="SawNew"/></effect>
			</case>
		</rule>
	</model>
	<model trigger="a_m">
		<rule>
			<case>
				<effect prob="1"><set var="u_m" value="{a_m}"/></effect>
			</case>
		</rule>
	</model>
</domain>
