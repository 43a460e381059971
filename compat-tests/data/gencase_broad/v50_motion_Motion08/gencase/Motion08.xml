<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:01">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.02">
                <pointmin x="0" y="0" z="0" />
                <pointmax x="7" y="3.5" z="2.5" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="solid" />
                    <setdpctes ctespherenumsides="32" />
                    <setdpctes ctecylindernumsides="32" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="6.4" y="3.4" z="0.02" />
                    </drawbox>
                    <setmkbound mk="200" />
                    <drawsphere radius="0.2">
                        <point x="0.2" y="3.2" z="2.22" />
                    </drawsphere>
                    <setmkbound mk="150" />
                    <drawcylinder radius="0.12" mask="1">
                        <point x="0.2" y="3.2" z="0.02" />
                        <point x="0.2" y="3.2" z="0.03" />
                    </drawcylinder>
                    <setmkbound mk="151" />
                    <drawcylinder radius="0.2" mask="1">
                        <point x="0.2" y="3.41" z="2.22" />
                        <point x="0.2" y="3.4" z="2.22" />
                    </drawcylinder>
                    <setmkbound mk="152" />
                    <drawcylinder radius="0.2" mask="1">
                        <point x="-0.01" y="3.2" z="2.22" />
                        <point x="0" y="3.2" z="2.22" />
                    </drawcylinder>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="200">
                <begin mov="1" start="0" />
                <mvfile id="1" duration="10">
                    <file name="Motion08mov_f3.txt" fields="4" fieldtime="0" fieldx="1" fieldy="2" fieldz="3" />
                </mvfile>
            </objreal>
            <objreal ref="150">
                <begin mov="1" start="0" />
                <mvfile id="1" duration="8" next="2">
                    <file name="Motion08mov_f3.txt" fields="4" fieldtime="0" fieldx="1" fieldy="2" />
                </mvfile>
                <mvrect id="2" duration="-1">
                    <vel x="0" y="0" z="-0.02" />
                </mvrect>
            </objreal>
            <objreal ref="151">
                <begin mov="1" start="0" />
                <mvfile id="1" duration="10">
                    <file name="Motion08mov_f3.txt" fields="4" fieldtime="0" fieldx="1" fieldz="3" />
                </mvfile>
            </objreal>
            <objreal ref="152">
                <begin mov="1" start="0" />
                <mvfile id="1" duration="10">
                    <file name="Motion08mov_f3.txt" fields="4" fieldtime="0" fieldy="2" fieldz="3" />
                </mvfile>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="TimeMax" value="10" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" comment="Time out data" units_comment="seconds" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="114834" nb="114834" nbf="109742" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="0" z="0" />
                    <posmax x="6.4" y="3.42" z="2.42" />
                </positions>
                <fixed count="109742" id="0-109741" mkcount="1" mkvalues="10" />
                <moving count="5092" id="109742-114833" mkcount="4" mkvalues="160-162,210" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="109742" />
            <moving mkbound="150" mk="160" begin="109742" count="177" refmotion="0" />
            <moving mkbound="151" mk="161" begin="109919" count="414" refmotion="1" />
            <moving mkbound="152" mk="162" begin="110333" count="349" refmotion="2" />
            <moving mkbound="200" mk="210" begin="110682" count="4152" refmotion="3" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.02" units_comment="metres (m)" />
            <h value="0.034641016151" units_comment="metres (m)" />
            <b value="0" units_comment="Pascal (Pa)" />
            <massbound value="0.008" units_comment="kg" />
            <massfluid value="0.008" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="3">
                <begin mov="1" start="0" />
                <mvrectfile id="1" duration="10">
                    <file name="Motion08mov_f3.txt" fields="4" fieldtime="0" fieldx="1" fieldy="2" fieldz="3" />
                </mvrectfile>
            </objreal>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvrectfile id="1" duration="8" next="2">
                    <file name="Motion08mov_f3.txt" fields="4" fieldtime="0" fieldx="1" fieldy="2" />
                </mvrectfile>
                <mvrect id="2" duration="-1">
                    <vel x="0" y="0" z="-0.02" units_comment="m/s" />
                </mvrect>
            </objreal>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <mvrectfile id="1" duration="10">
                    <file name="Motion08mov_f3.txt" fields="4" fieldtime="0" fieldx="1" fieldz="3" />
                </mvrectfile>
            </objreal>
            <objreal ref="2">
                <begin mov="1" start="0" />
                <mvrectfile id="1" duration="10">
                    <file name="Motion08mov_f3.txt" fields="4" fieldtime="0" fieldy="2" fieldz="3" />
                </mvrectfile>
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="Motion08__Actual.vtk" mk="10,160-162,210" mkbound="0,150-152,200" />
        </vtkout>
    </execution>
</case>
