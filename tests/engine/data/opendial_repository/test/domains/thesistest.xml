<?xml version="1.0" encoding="UTF-8"?>

<domain>

	<initialstate>
	
		<variable id="A">
			<value prob="0.6">[a1]</value>
			<value prob="0.4">[a1,a2]</value>
		</variable>
		

<variable id="u_u">
<value prob="0.5">take the ball</value>
<value prob="0.2">take the basket</value>
<value prob="0.1">blabla</value>
</variable>

	</initialstate>

	<model type="prediction" trigger="a_m">

		<rule>
			<case>
				<condition>
					<if var="a_m" value="AskRepeat" />
				</condition>
				<effect prob="theta[0]">
					<set var="a_u^p" value="{a_u}" />
				</effect>
			</case>
		</rule>

	</model>


</domain>